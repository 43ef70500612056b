#ifndef DYNDERIV_SERVER_TOKEN_AUTH_H_
#define DYNDERIV_SERVER_TOKEN_AUTH_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "server/daemon_config.h"

namespace dynderiv::server {

// The token of an authorization header value "Bearer <token>" ("bearer"
// too), surrounding blanks stripped; UNAUTHENTICATED for any other form.
// The one parser of the header, for the clients' tokens and the Slurm
// workers' alike.
absl::StatusOr<absl::string_view> BearerToken(absl::string_view authorization);

struct Principal {
  std::string name;
  Role role = Role::kRead;
};

// Bearer tokens ("authorization: Bearer <token>") with roles: read < submit
// < admin. Only SHA-256 digests of the tokens are kept, compared in
// constant time, and no token value is ever logged or returned. With no
// tokens configured every caller is "anonymous" with the admin role (the
// config refuses that beyond loopback).
class TokenAuthenticator {
 public:
  explicit TokenAuthenticator(const std::vector<TokenEntry>& tokens);

  // `authorization`: the header value, empty when absent. UNAUTHENTICATED
  // for a missing, malformed or unknown token; PERMISSION_DENIED naming the
  // token's name, its role and the role `action` needs.
  absl::StatusOr<Principal> Authorize(absl::string_view authorization,
                                      Role needed,
                                      absl::string_view action) const;
  bool enabled() const { return !entries_.empty(); }

 private:
  struct Entry {
    std::string digest;
    Principal principal;
  };
  std::vector<Entry> entries_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_TOKEN_AUTH_H_
