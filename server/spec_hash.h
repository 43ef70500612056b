#ifndef DYNDERIV_SERVER_SPEC_HASH_H_
#define DYNDERIV_SERVER_SPEC_HASH_H_

#include <string>

namespace dynderiv::server {

// SHA-256 (lower-case hex) of a case's canonical bytes
// (spec::ResolvedCase::canonical_bytes, solver/spec/canonical_spec.h: the
// defaulted spec without name, tags, threads and checkpoint interval), so
// the same physics under another label, or with its defaults written out,
// is recognised as the same case.
std::string CanonicalSpecHash(const std::string& canonical_bytes);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SPEC_HASH_H_
