#ifndef DYNDERIV_SOLVER_NUMERICS_FNV1A_H_
#define DYNDERIV_SOLVER_NUMERICS_FNV1A_H_

#include <cstddef>
#include <cstdint>

namespace dynderiv::numerics {

// FNV-1a, 64 bit (Fowler, Noll & Vo): a checksum against torn or damaged
// files and a fingerprint of canonical bytes, not security.
inline uint64_t Fnv1a(const char* data, size_t n,
                      uint64_t h = 14695981039346656037u) {
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211u;
  }
  return h;
}

}  // namespace dynderiv::numerics

#endif  // DYNDERIV_SOLVER_NUMERICS_FNV1A_H_
