#ifndef DYNDERIV_CLIENT_OPTION_HINTS_H_
#define DYNDERIV_CLIENT_OPTION_HINTS_H_

// What an option's value is, written into its CLI11 type name, so that the
// help shows it (`--state {QUEUED,RUNNING,...}`, `--out DIR`) and the shell
// completion (completion_command.h) reads it from the same place.

#include <google/protobuf/descriptor.h>

#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_join.h"

namespace dynderiv::client {

inline constexpr char kFileValue[] = "FILE";
inline constexpr char kDirectoryValue[] = "DIR";

// "{a,b,c}": one of these words.
inline std::string ChoiceValue(const std::vector<std::string>& words) {
  return "{" + absl::StrJoin(words, ",") + "}";
}

// The names of a proto enum's values, leaving out *_UNSPECIFIED.
inline std::vector<std::string> EnumWords(
    const google::protobuf::EnumDescriptor* e) {
  std::vector<std::string> out;
  for (int i = 0; i < e->value_count(); ++i) {
    if (!absl::EndsWith(e->value(i)->name(), "_UNSPECIFIED")) {
      out.push_back(e->value(i)->name());
    }
  }
  return out;
}

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_OPTION_HINTS_H_
