#ifndef DYNDERIV_SERVER_TOKEN_DIGEST_H_
#define DYNDERIV_SERVER_TOKEN_DIGEST_H_

#include <string>

#include "absl/strings/string_view.h"

namespace dynderiv::server {

// The SHA-256 of a secret (32 bytes): what the daemon keeps of a token.
std::string TokenDigest(absl::string_view token);
// Compares two digests in constant time.
bool SameDigest(absl::string_view a, absl::string_view b);
// A new secret: 32 random bytes from OpenSSL's generator, as 64 hex
// digits; "" when the generator fails.
std::string NewSecretToken();

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_TOKEN_DIGEST_H_
