#include "solver/spec/case_file.h"

#include <google/protobuf/util/json_util.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace dynderiv::spec {

absl::StatusOr<v1::CaseSpec> ParseCaseJson(const std::string& json,
                                           const std::string& source) {
  v1::CaseSpec spec;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status =
      google::protobuf::util::JsonStringToMessage(json, &spec, options);
  if (!status.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(
        source, ": not a valid case spec: ", status.message().as_string()));
  }
  return spec;
}

absl::StatusOr<v1::CaseSpec> ReadCaseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(
        absl::StrCat(path, ": cannot open: ", std::strerror(errno)));
  }
  const std::string json{std::istreambuf_iterator<char>(in),
                         std::istreambuf_iterator<char>()};
  return ParseCaseJson(json, path);
}

}  // namespace dynderiv::spec
