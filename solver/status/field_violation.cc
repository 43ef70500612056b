#include "solver/status/field_violation.h"

#include <cstdint>

#include "absl/strings/cord.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "dynderiv/v1/field_violation.pb.h"

namespace dynderiv {
namespace {

constexpr char kPayloadUrl[] =
    "type.googleapis.com/dynderiv.v1.FieldViolations";

// `text` with every byte that does not start a well-formed UTF-8 sequence
// (RFC 3629: no overlongs, surrogates or code points past U+10FFFF)
// replaced by U+FFFD. A violation quotes what the user sent, and protobuf
// refuses to parse a string field that is not UTF-8: the violations would
// be lost on the way to the client.
std::string ValidUtf8(absl::string_view text) {
  std::string out;
  out.reserve(text.size());
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    size_t length = 0;
    uint32_t low = 0;
    if (c < 0x80) {
      length = 1;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2, low = 0x80;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3, low = 0x800;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4, low = 0x10000;
    }
    bool ok = length > 0 && i + length <= text.size();
    uint32_t code = length == 1 ? c : c & (0x7F >> length);
    for (size_t k = 1; ok && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      ok = (next & 0xC0) == 0x80;
      code = (code << 6) | (next & 0x3F);
    }
    ok = ok && code >= low && code <= 0x10FFFF &&
         !(code >= 0xD800 && code <= 0xDFFF);
    if (ok) {
      out.append(text.data() + i, length);
      i += length;
    } else {
      out.append("\xEF\xBF\xBD");
      ++i;
    }
  }
  return out;
}

std::string Describe(const FieldViolation& v) {
  if (v.value.empty()) return absl::StrCat(v.path, ": ", v.allowed);
  return absl::StrCat(v.path, " = ", v.value, ": ", v.allowed);
}

absl::Status WithPayload(const std::vector<FieldViolation>& list) {
  v1::FieldViolations payload;
  std::vector<std::string> lines;
  for (const FieldViolation& given : list) {
    const FieldViolation v{ValidUtf8(given.path), ValidUtf8(given.value),
                           ValidUtf8(given.allowed)};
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
