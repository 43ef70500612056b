#ifndef DYNDERIV_SOLVER_SPEC_ENUM_NAMES_H_
#define DYNDERIV_SOLVER_SPEC_ENUM_NAMES_H_

#include <google/protobuf/descriptor.h>

#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_join.h"

namespace dynderiv::spec {

// "A, B, C": the values of a proto enum from its descriptor, without the
// *_UNSPECIFIED zero, so that messages list what the contract allows and
// never drift from it. Use: EnumValueList(v1::CaseState_descriptor()).
inline std::string EnumValueList(
    const google::protobuf::EnumDescriptor* descriptor) {
  std::vector<std::string> names;
  for (int i = 0; i < descriptor->value_count(); ++i) {
    const std::string& name = descriptor->value(i)->name();
    if (!absl::EndsWith(name, "_UNSPECIFIED")) names.push_back(name);
  }
  return absl::StrJoin(names, ", ");
}

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_ENUM_NAMES_H_
