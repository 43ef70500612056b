#include "server/token_auth.h"

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "server/token_digest.h"

namespace dynderiv::server {

absl::StatusOr<absl::string_view> BearerToken(absl::string_view authorization) {
  absl::string_view token = authorization;
  if (!absl::ConsumePrefix(&token, "Bearer ") &&
      !absl::ConsumePrefix(&token, "bearer ")) {
    return absl::UnauthenticatedError(
        "the authorization metadata must read \"Bearer <token>\"");
  }
  return absl::StripAsciiWhitespace(token);
}

TokenAuthenticator::TokenAuthenticator(const std::vector<TokenEntry>& tokens) {
  for (const TokenEntry& t : tokens) {
    entries_.push_back({TokenDigest(t.token), {t.name, t.role}});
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
  auto token = BearerToken(authorization);
  if (!token.ok()) return token.status();
  const std::string digest = TokenDigest(*token);
  const Principal* found = nullptr;
  // Every entry is compared, so the time taken says nothing of which.
  for (const Entry& e : entries_) {
    if (SameDigest(e.digest, digest)) {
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
