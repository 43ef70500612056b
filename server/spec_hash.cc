#include "server/spec_hash.h"

#include <openssl/evp.h>

#include "absl/strings/escaping.h"

namespace dynderiv::server {

std::string CanonicalSpecHash(const std::string& canonical_bytes) {
  const std::string& bytes = canonical_bytes;
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(),
             nullptr);
  return absl::BytesToHexString(
      absl::string_view(reinterpret_cast<const char*>(digest), length));
}

}  // namespace dynderiv::server
