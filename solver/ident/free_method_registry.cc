#include <array>

#include "solver/ident/free_methods.h"

namespace dynderiv::ident {

std::span<const FreeMethod> FreeMethods() {
  static constexpr std::array<FreeMethod, 3> kMethods = {{
      {"fit", &ModalFitMethod},
      {"logdec", &LogDecrementMethod},
      {"regression", &FreeRegressionMethod},
  }};
  return kMethods;
}

}  // namespace dynderiv::ident
