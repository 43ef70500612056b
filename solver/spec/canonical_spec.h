#ifndef DYNDERIV_SOLVER_SPEC_CANONICAL_SPEC_H_
#define DYNDERIV_SOLVER_SPEC_CANONICAL_SPEC_H_

#include <cstdint>
#include <string>

#include "dynderiv/v1/case.pb.h"

namespace dynderiv::spec {

// The one canonical form of a case, used by the checkpoint fingerprint and
// the daemon's dedup hash alike: the spec with its defaults applied (so an
// explicit default and an omitted field are the same case), serialized
// deterministically, without the fields that do not change a single
// number of the result:
//   name, tags                    labels for people and search;
//   numerics.threads              results do not depend on the thread count;
//   numerics.checkpoint_interval  a resume is bit for bit whatever it is.
// A grid.plot3d_file or grid.cgns_file enters by its path, not its content.
//
// REQUIRES: `defaulted` has its defaults applied (ResolveCase does it).
std::string CanonicalBytes(const v1::CaseSpec& defaulted);

// FNV-1a of the canonical bytes.
uint64_t CanonicalFingerprint(const std::string& canonical_bytes);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_CANONICAL_SPEC_H_
