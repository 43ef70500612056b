#include "solver/spec/canonical_spec.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include "solver/numerics/fnv1a.h"

namespace dynderiv::spec {

std::string CanonicalBytes(const v1::CaseSpec& defaulted) {
  v1::CaseSpec canonical = defaulted;
  canonical.clear_name();
  canonical.clear_tags();
  canonical.mutable_numerics()->clear_threads();
  canonical.mutable_numerics()->clear_checkpoint_interval();
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    // Maps and unknown fields in a fixed order.
    coded.SetSerializationDeterministic(true);
    canonical.SerializeToCodedStream(&coded);
  }
  return bytes;
}

uint64_t CanonicalFingerprint(const std::string& canonical_bytes) {
  return numerics::Fnv1a(canonical_bytes.data(), canonical_bytes.size());
}

}  // namespace dynderiv::spec
