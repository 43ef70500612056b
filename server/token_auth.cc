#include "server/token_auth.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

namespace dynderiv::server {
namespace {

std::string Digest(absl::string_view text) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(text.data(), text.size(), digest, &length, EVP_sha256(), nullptr);
  return std::string(reinterpret_cast<const char*>(digest), length);
}

}  // namespace

TokenAuthenticator::TokenAuthenticator(const std::vector<TokenEntry>& tokens) {
  for (const TokenEntry& t : tokens) {
    entries_.push_back({Digest(t.token), {t.name, t.role}});
  }
}

absl::StatusOr<Principal> TokenAuthenticator::Authorize(
    absl::string_view authorization, Role needed,
    absl::string_view action) const {
  if (entries_.empty()) return Principal{"anonymous", Role::kAdmin};
  if (authorization.empty()) {
    return absl::UnauthenticatedError(absl::StrCat(
        action,
        " needs a bearer token: send the metadata \"authorization: "
        "Bearer <token>\" (dynderiv --token, or DYNDERIV_TOKEN)"));
  }
  absl::string_view token = authorization;
  if (!absl::ConsumePrefix(&token, "Bearer ") &&
      !absl::ConsumePrefix(&token, "bearer ")) {
    return absl::UnauthenticatedError(
        "the authorization metadata must read \"Bearer <token>\"");
  }
  token = absl::StripAsciiWhitespace(token);
  const std::string digest = Digest(token);
  const Principal* found = nullptr;
  // Every entry is compared, so the time taken says nothing of which.
  for (const Entry& e : entries_) {
    if (CRYPTO_memcmp(e.digest.data(), digest.data(), digest.size()) == 0) {
      found = &e.principal;
    }
  }
  if (found == nullptr) {
    return absl::UnauthenticatedError("the bearer token is not known");
  }
  if (found->role < needed) {
    return absl::PermissionDeniedError(absl::StrCat(
        "token \"", found->name, "\" has the ", RoleName(found->role),
        " role; ", action, " needs ", RoleName(needed)));
  }
  return *found;
}

}  // namespace dynderiv::server
