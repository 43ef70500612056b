#ifndef DYNDERIV_SOLVER_IDENT_METHOD_SELECTION_H_
#define DYNDERIV_SOLVER_IDENT_METHOD_SELECTION_H_

#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

// Looks the requested keys up in a method registry (entries with a `key`
// member), keeping registry order; empty `keys` selects every method. An
// unknown or repeated key is an error that lists the allowed keys.
template <typename Method>
absl::StatusOr<std::vector<const Method*>> SelectMethods(
    std::span<const Method> registry, const std::vector<std::string>& keys,
    absl::string_view motion) {
  std::vector<const Method*> selected;
  std::vector<absl::string_view> allowed;
  for (const Method& m : registry) allowed.push_back(m.key);
  for (const std::string& key : keys) {
    bool found = false;
    for (const Method& m : registry) found = found || m.key == key;
    if (!found) {
      return absl::InvalidArgumentError(
          absl::StrCat("unknown identification method '", key, "' for ", motion,
                       " motion; allowed: ", absl::StrJoin(allowed, ", ")));
    }
  }
  for (const Method& m : registry) {
    int count = 0;
    for (const std::string& key : keys) count += key == m.key ? 1 : 0;
    if (count > 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          "identification method '", m.key, "' is listed ", count, " times"));
    }
    if (keys.empty() || count == 1) selected.push_back(&m);
  }
  return selected;
}

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_METHOD_SELECTION_H_
