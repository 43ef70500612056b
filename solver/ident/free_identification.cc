#include "solver/ident/free_identification.h"

#include "absl/strings/str_cat.h"
#include "solver/ident/free_methods.h"
#include "solver/ident/method_selection.h"

namespace dynderiv::ident {

absl::StatusOr<IdentificationResult> IdentifyFree(const TimeHistory& history,
                                                  const FreeOptions& options) {
  absl::StatusOr<std::vector<const FreeMethod*>> methods =
      SelectMethods(FreeMethods(), options.methods, "free");
  if (!methods.ok()) return methods.status();
  absl::StatusOr<FreeProblem> problem = PrepareFreeProblem(history, options);
  if (!problem.ok()) return problem.status();

  IdentificationResult result;
  const ModalRoots& roots = problem->regression.roots;
  result.regime = std::string(DampingRegimeName(roots.regime));
  result.frequency =
      roots.regime == DampingRegime::kOscillatory ? roots.nu : 0.0;
  result.cycles_used = problem->regression.cycles;
  result.window_start = problem->t0;
  result.window_end = problem->t0 + problem->tau.back();
  if (roots.regime == DampingRegime::kOscillatory && roots.lambda > 0.0) {
    result.warnings.emplace_back(
        "the oscillation grows (positive real root): the body is dynamically "
        "unstable at this condition");
  }
  if (roots.regime == DampingRegime::kCritical) {
    result.warnings.emplace_back(
        "the damping is critical within its uncertainty; the roots were "
        "taken as a double root");
  }

  for (const FreeMethod* method : *methods) {
    absl::StatusOr<FreeEstimate> e = method->fn(*problem);
    if (!e.ok()) {
      if (absl::IsFailedPrecondition(e.status())) {
        result.warnings.push_back(
            absl::StrCat(method->key, " skipped: ", e.status().message()));
        continue;
      }
      return absl::Status(
          e.status().code(),
          absl::StrCat(method->key, ": ", e.status().message()));
    }
    if (method->key == "fit" &&
        e->roots.regime == DampingRegime::kOscillatory) {
      result.frequency = e->roots.nu;
    }
    result.derivatives.push_back({"Cm_alpha", std::string(method->key),
                                  e->cm_alpha, e->cm_alpha_se,
                                  Normalization::kLOverV, false});
    result.derivatives.push_back(
        {"Cm_q_plus_alphadot", std::string(method->key), e->cm_damping,
         e->cm_damping_se, Normalization::kLOverV, true});
    result.warnings.insert(result.warnings.end(), e->warnings.begin(),
                           e->warnings.end());
  }
  if (result.derivatives.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "no selected method applies to this ", result.regime,
        " response: ", result.warnings.empty() ? "" : result.warnings.back()));
  }
  return result;
}

}  // namespace dynderiv::ident
