#include "server/spec_hash.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <openssl/evp.h>

#include "absl/strings/escaping.h"

namespace dynderiv::server {

std::string CanonicalSpecHash(const v1::CaseSpec& spec) {
  v1::CaseSpec canonical = spec;
  canonical.clear_name();
  canonical.clear_tags();
  if (canonical.has_numerics()) {
    canonical.mutable_numerics()->clear_threads();
    canonical.mutable_numerics()->clear_checkpoint_interval();
    // `"numerics": {}` and no numerics both mean the defaults.
    if (canonical.numerics().ByteSizeLong() == 0) canonical.clear_numerics();
  }
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    // Maps and unknown fields in a fixed order.
    coded.SetSerializationDeterministic(true);
    canonical.SerializeToCodedStream(&coded);
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(),
             nullptr);
  return absl::BytesToHexString(
      absl::string_view(reinterpret_cast<const char*>(digest), length));
}

}  // namespace dynderiv::server
