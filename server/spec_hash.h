#ifndef DYNDERIV_SERVER_SPEC_HASH_H_
#define DYNDERIV_SERVER_SPEC_HASH_H_

#include <string>

#include "dynderiv/v1/case.pb.h"

namespace dynderiv::server {

// SHA-256 (lower-case hex) of the spec's canonical form: the fields that
// change the computed numbers, in deterministic proto serialization. The
// name, the tags and the controls that leave the numbers alone
// (numerics.threads, numerics.checkpoint_interval) are left out, so the
// same physics under another label is recognised as the same case. In
// proto3 an unset scalar and one set to its default serialize alike, so
// `"cfl": 0` and a missing cfl hash alike — both mean "the default".
std::string CanonicalSpecHash(const v1::CaseSpec& spec);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SPEC_HASH_H_
