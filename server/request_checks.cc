#include "server/request_checks.h"

#include <cmath>

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "solver/spec/enum_names.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

using absl::StrCat;

bool NameCharacter(char c) {
  return absl::ascii_isalnum(c) || c == ' ' || c == '_' || c == '.' ||
         c == '+' || c == '-' || c == ':' || c == ',' || c == '(' || c == ')';
}

absl::StatusOr<uint32_t> PageSize(uint32_t value, uint32_t fallback,
                                  uint32_t max, const char* field) {
  if (value == 0) return fallback;
  if (value > max) {
    return InvalidField(
        field, StrCat(value),
        StrCat("must be in [1, ", max, "] (0: ", fallback, ")"));
  }
  return value;
}

absl::Status CheckRange(const v1::Range& r, const std::string& field) {
  for (const auto& [has, value, bound] :
       {std::tuple{r.has_min(), r.min(), "min"},
        std::tuple{r.has_max(), r.max(), "max"}}) {
    if (has && !std::isfinite(value)) {
      return InvalidField(StrCat(field, ".", bound), FieldValue(value),
                          "must be finite");
    }
  }
  if (r.has_min() && r.has_max() && r.min() > r.max()) {
    return InvalidField(
        StrCat(field, ".min"), FieldValue(r.min()),
        StrCat("must not be above ", field, ".max = ", FieldValue(r.max())));
  }
  return absl::OkStatus();
}

absl::Status CheckStrings(
    const google::protobuf::RepeatedPtrField<std::string>& list,
    const char* field, int max_count, size_t max_length) {
  if (list.size() > max_count) {
    return InvalidField(field, StrCat(list.size(), " entries"),
                        StrCat("at most ", max_count, " are allowed"));
  }
  for (int i = 0; i < list.size(); ++i) {
    if (list[i].empty() || list[i].size() > max_length) {
      return InvalidField(StrCat(field, "[", i, "]"),
                          StrCat(list[i].size(), " characters"),
                          StrCat("1..", max_length, " are allowed"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

void CheckLabel(const std::string& value, const std::string& field,
                size_t max_length, FieldViolationList& violations) {
  if (value.empty() || value.size() > max_length) {
    violations.Add(field, absl::StrCat(value.size(), " characters"),
                   absl::StrCat("1..", max_length, " are allowed"));
    return;
  }
  for (char c : value) {
    if (!NameCharacter(c)) {
      violations.Add(
          field, absl::StrCat("\"", value.substr(0, 64), "\""),
          absl::StrCat("contains '", absl::CEscape(std::string(1, c)),
                       "'; allowed are letters, digits, space and "
                       "_ . + - : , ( )"));
      return;
    }
  }
}

absl::Status CheckNormalization(v1::Normalization n, const char* field) {
  if (!v1::Normalization_IsValid(n)) {
    return InvalidField(
        field, StrCat(int{n}),
        StrCat("one of ", spec::EnumValueList(v1::Normalization_descriptor()),
               " (or unspecified)"));
  }
  return absl::OkStatus();
}

absl::StatusOr<uint32_t> CheckListCases(const v1::ListCasesRequest& r) {
  for (int i = 0; i < r.states_size(); ++i) {
    if (!v1::CaseState_IsValid(r.states(i)) ||
        r.states(i) == v1::CASE_STATE_UNSPECIFIED) {
      return InvalidField(
          StrCat("states[", i, "]"), StrCat(r.states(i)),
          StrCat("one of ", spec::EnumValueList(v1::CaseState_descriptor())));
    }
  }
  RETURN_IF_ERROR(CheckStrings(r.tags(), "tags", 32, 64));
  if (r.name_contains().size() > 128) {
    return InvalidField("name_contains",
                        StrCat(r.name_contains().size(), " characters"),
                        "at most 128 are allowed");
  }
  return PageSize(r.page_size(), 50, 1000, "page_size");
}

absl::StatusOr<uint32_t> CheckTimeHistory(const v1::GetTimeHistoryRequest& r) {
  RETURN_IF_ERROR(CheckStrings(r.channels(), "channels", 64, 64));
  return PageSize(r.chunk_size(), 1000, 10000, "chunk_size");
}

absl::StatusOr<uint32_t> CheckQuery(const v1::QueryDerivativesRequest& r) {
  if (!v1::GeometryFamily_IsValid(r.geometry_family())) {
    return InvalidField(
        "geometry_family", StrCat(r.geometry_family()),
        StrCat("one of ", spec::EnumValueList(v1::GeometryFamily_descriptor()),
               " (or unspecified)"));
  }
  if (r.geometry_parameters_size() > 32) {
    return InvalidField("geometry_parameters",
                        StrCat(r.geometry_parameters_size(), " entries"),
                        "at most 32 are allowed");
  }
  for (const auto& [name, range] : r.geometry_parameters()) {
    if (name.empty() || name.size() > 128) {
      return InvalidField("geometry_parameters",
                          StrCat("a key of ", name.size(), " characters"),
                          "keys have 1..128 characters");
    }
    RETURN_IF_ERROR(
        CheckRange(range, absl::StrCat("geometry_parameters[\"", name, "\"]")));
  }
  for (const auto& [range, field] :
       {std::pair{&r.mach(), "mach"}, std::pair{&r.alpha_deg(), "alpha_deg"},
        std::pair{&r.reduced_frequency(), "reduced_frequency"},
        std::pair{&r.amplitude_deg(), "amplitude_deg"},
        std::pair{&r.cg_x_fraction(), "cg_x_fraction"}}) {
    RETURN_IF_ERROR(CheckRange(*range, field));
  }
  RETURN_IF_ERROR(CheckStrings(r.names(), "names", 64, 64));
  RETURN_IF_ERROR(CheckStrings(r.methods(), "methods", 32, 64));
  RETURN_IF_ERROR(CheckNormalization(r.normalization(), "normalization"));
  if (r.flow_models_size() > 8) {
    return InvalidField("flow_models", StrCat(r.flow_models_size(), " entries"),
                        "at most 8 are allowed");
  }
  for (int i = 0; i < r.flow_models_size(); ++i) {
    const int model = r.flow_models(i);
    if (model == v1::FlowSpec::MODEL_UNSPECIFIED ||
        !v1::FlowSpec::Model_IsValid(model)) {
      return InvalidField(StrCat("flow_models[", i, "]"), StrCat(model),
                          "one of EULER (1), LAMINAR (2), RANS_SA (3)");
    }
  }
  if (r.time_methods_size() > 4) {
    return InvalidField("time_methods",
                        StrCat(r.time_methods_size(), " entries"),
                        "at most 4 are allowed");
  }
  for (int i = 0; i < r.time_methods_size(); ++i) {
    const int method = r.time_methods(i);
    if (method == v1::TIME_METHOD_UNSPECIFIED ||
        !v1::TimeMethod_IsValid(method)) {
      return InvalidField(StrCat("time_methods[", i, "]"), StrCat(method),
                          "one of DUAL_TIME (1), HARMONIC_BALANCE (2)");
    }
  }
  return PageSize(r.page_size(), 1000, 10000, "page_size");
}

}  // namespace dynderiv::server
