#include <array>

#include "solver/ident/forced_methods.h"

namespace dynderiv::ident {

std::span<const ForcedMethod> ForcedMethods() {
  static constexpr std::array<ForcedMethod, 5> kMethods = {{
      {"integral", &IntegralMethod},
      {"fft", &FourierMethod},
      {"czt", &ChirpZMethod},
      {"phase", &PhaseMethod},
      {"regression", &RegressionMethod},
  }};
  return kMethods;
}

}  // namespace dynderiv::ident
