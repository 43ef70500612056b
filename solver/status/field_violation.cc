#include "solver/status/field_violation.h"

#include "absl/strings/cord.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "dynderiv/v1/field_violation.pb.h"

namespace dynderiv {
namespace {

constexpr char kPayloadUrl[] =
    "type.googleapis.com/dynderiv.v1.FieldViolations";

std::string Describe(const FieldViolation& v) {
  if (v.value.empty()) return absl::StrCat(v.path, ": ", v.allowed);
  return absl::StrCat(v.path, " = ", v.value, ": ", v.allowed);
}

absl::Status WithPayload(const std::vector<FieldViolation>& list) {
  v1::FieldViolations payload;
  std::vector<std::string> lines;
  for (const FieldViolation& v : list) {
    auto* p = payload.add_violations();
    p->set_path(v.path);
    p->set_value(v.value);
    p->set_allowed(v.allowed);
    lines.push_back(Describe(v));
  }
  const std::string message =
      lines.size() == 1
          ? lines[0]
          : absl::StrCat(lines.size(),
                         " fields are invalid: ", absl::StrJoin(lines, "; "));
  absl::Status status = absl::InvalidArgumentError(message);
  status.SetPayload(kPayloadUrl, absl::Cord(payload.SerializeAsString()));
  return status;
}

}  // namespace

absl::Status InvalidField(std::string path, std::string value,
                          std::string allowed) {
  return WithPayload(
      {FieldViolation{std::move(path), std::move(value), std::move(allowed)}});
}

std::vector<FieldViolation> FieldViolationsOf(const absl::Status& status) {
  std::vector<FieldViolation> out;
  if (status.code() != absl::StatusCode::kInvalidArgument) return out;
  const auto payload = status.GetPayload(kPayloadUrl);
  if (!payload) return out;
  v1::FieldViolations parsed;
  if (!parsed.ParseFromString(std::string(*payload))) return out;
  for (const auto& v : parsed.violations()) {
    out.push_back({v.path(), v.value(), v.allowed()});
  }
  return out;
}

absl::Status PrefixFieldPaths(const absl::Status& status,
                              absl::string_view prefix) {
  if (status.code() != absl::StatusCode::kInvalidArgument) return status;
  std::vector<FieldViolation> found = FieldViolationsOf(status);
  if (found.empty()) {
    return InvalidField(std::string(prefix), "", std::string(status.message()));
  }
  for (FieldViolation& v : found) v.path = absl::StrCat(prefix, ".", v.path);
  return WithPayload(found);
}

absl::Status WithMessagePrefix(const absl::Status& status,
                               absl::string_view prefix) {
  if (status.ok()) return status;
  absl::Status out(status.code(), absl::StrCat(prefix, ": ", status.message()));
  status.ForEachPayload([&](absl::string_view url, const absl::Cord& payload) {
    out.SetPayload(url, payload);
  });
  return out;
}

void FieldViolationList::Add(std::string path, std::string value,
                             std::string allowed) {
  violations_.push_back(
      {std::move(path), std::move(value), std::move(allowed)});
}

bool FieldViolationList::Add(const absl::Status& status) {
  if (status.ok()) return true;
  std::vector<FieldViolation> found = FieldViolationsOf(status);
  if (found.empty()) {
    if (other_.ok()) other_ = status;
  }
  for (FieldViolation& v : found) violations_.push_back(std::move(v));
  return false;
}

absl::Status FieldViolationList::ToStatus() const {
  if (!violations_.empty()) return WithPayload(violations_);
  return other_;
}

std::string FieldValue(double value) { return absl::StrFormat("%g", value); }

}  // namespace dynderiv
