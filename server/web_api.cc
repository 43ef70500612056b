#include "server/web_api.h"

#include <google/protobuf/util/json_util.h>

#include <set>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "server/case_id.h"
#include "server/request_checks.h"
#include "solver/spec/enum_names.h"
#include "solver/status/field_violation.h"

namespace dynderiv::server {
namespace {

using nlohmann::json;
using Params = std::multimap<std::string, std::string>;

json ToJson(const google::protobuf::Message& m) {
  std::string text;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  (void)google::protobuf::util::MessageToJsonString(m, &text, options);
  return json::parse(text);
}

std::string One(const Params& q, const std::string& key) {
  auto it = q.find(key);
  return it == q.end() ? "" : it->second;
}

std::vector<std::string> All(const Params& q, const std::string& key) {
  std::vector<std::string> out;
  auto [begin, end] = q.equal_range(key);
  for (auto it = begin; it != end; ++it) {
    for (auto part : absl::StrSplit(it->second, ',', absl::SkipEmpty())) {
      out.emplace_back(part);
    }
  }
  return out;
}

absl::Status Invalid(const std::string& key, const std::string& value,
                     const std::string& allowed) {
  return InvalidField(key, absl::StrCat("\"", value.substr(0, 64), "\""),
                      absl::StrCat("must be ", allowed));
}

absl::StatusOr<uint32_t> Unsigned(const Params& q, const std::string& key) {
  const std::string v = One(q, key);
  uint32_t n = 0;
  if (!v.empty() && !absl::SimpleAtoi(v, &n)) {
    return Invalid(key, v, "a non-negative integer");
  }
  return n;
}

absl::Status Bound(const Params& q, const std::string& key,
                   std::function<void(double)> set) {
  const std::string v = One(q, key);
  if (v.empty()) return absl::OkStatus();
  double x = 0;
  if (!absl::SimpleAtod(v, &x)) return Invalid(key, v, "a number");
  set(x);
  return absl::OkStatus();
}

absl::StatusOr<v1::Normalization> NormalizationOf(const Params& q) {
  const std::string v = One(q, "normalization");
  if (v.empty() || v == "L_OVER_V") return v1::L_OVER_V;
  if (v == "L_OVER_2V") return v1::L_OVER_2V;
  return Invalid("normalization", v, "L_OVER_V or L_OVER_2V");
}

// Ranges named <key>_min / <key>_max.
absl::Status RangeOf(const Params& q, const std::string& key, v1::Range* r) {
  if (auto s = Bound(q, key + "_min", [&](double x) { r->set_min(x); });
      !s.ok()) {
    return s;
  }
  return Bound(q, key + "_max", [&](double x) { r->set_max(x); });
}

}  // namespace

std::string ReplyText(const WebReply& reply) {
  return reply.body.dump(-1, ' ', false,
                         nlohmann::json::error_handler_t::replace);
}

WebReply ErrorReply(const absl::Status& status) {
  int code = 500;
  switch (status.code()) {
    case absl::StatusCode::kOk:
      code = 200;
      break;
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kFailedPrecondition:
    case absl::StatusCode::kOutOfRange:
      code = 400;
      break;
    case absl::StatusCode::kNotFound:
      code = 404;
      break;
    case absl::StatusCode::kUnauthenticated:
      code = 401;
      break;
    case absl::StatusCode::kPermissionDenied:
      code = 403;
      break;
    case absl::StatusCode::kResourceExhausted:
      code = 429;
      break;
    case absl::StatusCode::kUnavailable:
      code = 503;
      break;
    default:
      break;
  }
  nlohmann::json body = {{"error", std::string(status.message())}};
  // Every bad parameter as data, the same violations gRPC's BadRequest
  // and the CLI show.
  const std::vector<FieldViolation> violations = FieldViolationsOf(status);
  if (!violations.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const FieldViolation& v : violations) {
      list.push_back(
          {{"field", v.path}, {"value", v.value}, {"allowed", v.allowed}});
    }
    body["violations"] = std::move(list);
  }
  return {code, std::move(body)};
}

WebReply WebApi::Cases(const Params& q) {
  v1::ListCasesRequest r;
  for (const std::string& s : All(q, "state")) {
    v1::CaseState state;
    if (!v1::CaseState_Parse(s, &state) ||
        state == v1::CASE_STATE_UNSPECIFIED) {
      return ErrorReply(Invalid(
          "state", s,
          absl::StrCat("one of ",
                       spec::EnumValueList(v1::CaseState_descriptor()))));
    }
    r.add_states(state);
  }
  for (const std::string& t : All(q, "tag")) r.add_tags(t);
  r.set_name_contains(One(q, "name"));
  r.set_page_token(One(q, "page_token"));
  auto size = Unsigned(q, "page_size");
  if (!size.ok()) return ErrorReply(size.status());
  r.set_page_size(*size);
  auto page_size = CheckListCases(r);
  if (!page_size.ok()) return ErrorReply(page_size.status());
  auto page = cases_.List(r, *page_size);
  if (!page.ok()) return ErrorReply(page.status());
  json body = ToJson(*page);
  // The headline (pitch damping by the first method) of every succeeded
  // case on the page, in one query.
  std::vector<int64_t> ids;
  for (const v1::Case& c : page->cases()) {
    auto id = ParseCaseId(c.id(), "id");
    if (id.ok() && c.state() == v1::SUCCEEDED) ids.push_back(*id);
  }
  auto headlines = derivatives_.Headlines(ids);
  if (!headlines.ok()) return ErrorReply(headlines.status());
  for (int n = 0; n < page->cases_size(); ++n) {
    json headline = nullptr;
    auto id = ParseCaseId(page->cases(n).id(), "id");
    if (id.ok()) {
      if (auto it = headlines->find(*id); it != headlines->end()) {
        headline = {{"name", "Cm_q_plus_alphadot"},
                    {"method", it->second.method},
                    {"value", it->second.value},
                    {"std_error", it->second.std_error}};
      }
    }
    body["cases"][n]["headline"] = std::move(headline);
  }
  return {200, body};
}

WebReply WebApi::Case(const std::string& text) {
  auto id = ParseCaseId(text, "id");
  if (!id.ok()) return ErrorReply(absl::NotFoundError(id.status().message()));
  auto c = cases_.Get(*id);
  if (!c.ok()) return ErrorReply(c.status());
  return {200, ToJson(*c)};
}

WebReply WebApi::History(const std::string& text, const Params& q) {
  auto id = ParseCaseId(text, "id");
  if (!id.ok()) return ErrorReply(absl::NotFoundError(id.status().message()));
  auto stride = Unsigned(q, "stride");
  if (!stride.ok()) return ErrorReply(stride.status());
  auto from = Unsigned(q, "from_step");
  if (!from.ok()) return ErrorReply(from.status());
  const std::vector<std::string> channels = All(q, "channels");
  if (channels.size() > 64) {
    return ErrorReply(absl::InvalidArgumentError("channels: at most 64"));
  }
  // The whole history in one answer, bounded: a stride keeps a long run
  // readable in a browser.
  constexpr uint32_t kMaxRows = 200000;
  auto slice =
      history_.Read(*id, channels, *from, std::max(1u, *stride), kMaxRows);
  if (!slice.ok()) return ErrorReply(slice.status());
  json body = {{"case_id", text}, {"steps", slice->steps}};
  json columns = json::object();
  for (size_t c = 0; c < slice->channels.size(); ++c) {
    columns[slice->channels[c]] = slice->columns[c];
  }
  body["channels"] = columns;
  body["truncated"] = slice->next_step >= 0;
  return {200, body};
}

WebReply WebApi::Residuals(const std::string& text) {
  auto id = ParseCaseId(text, "id");
  if (!id.ok()) return ErrorReply(absl::NotFoundError(id.status().message()));
  auto c = cases_.Get(*id);
  if (!c.ok()) return ErrorReply(c.status());
  auto rows = history_.Residuals(*id);
  if (!rows.ok()) return ErrorReply(rows.status());
  constexpr size_t kMaxRows = 200000;
  json iterations = json::array(), residuals = json::array();
  for (size_t n = 0; n < rows->size() && n < kMaxRows; ++n) {
    iterations.push_back((*rows)[n].first);
    residuals.push_back((*rows)[n].second);
  }
  return {200,
          {{"case_id", text},
           {"iterations", std::move(iterations)},
           {"residuals", std::move(residuals)},
           {"truncated", rows->size() > kMaxRows}}};
}

WebReply WebApi::Derivatives(const std::string& text, const Params& q) {
  auto id = ParseCaseId(text, "id");
  if (!id.ok()) return ErrorReply(absl::NotFoundError(id.status().message()));
  auto normalization = NormalizationOf(q);
  if (!normalization.ok()) return ErrorReply(normalization.status());
  auto d = derivatives_.Get(*id, *normalization);
  if (!d.ok()) return ErrorReply(d.status());
  return {200, ToJson(*d)};
}

WebReply WebApi::Query(const Params& q) {
  v1::QueryDerivativesRequest r;
  const std::string family = One(q, "family");
  if (!family.empty()) {
    v1::GeometryFamily f;
    if (!v1::GeometryFamily_Parse(family, &f)) {
      return ErrorReply(Invalid(
          "family", family,
          absl::StrCat("one of ",
                       spec::EnumValueList(v1::GeometryFamily_descriptor()))));
    }
    r.set_geometry_family(f);
  }
  for (const auto& [key, field] :
       {std::pair{"mach", r.mutable_mach()},
        std::pair{"alpha", r.mutable_alpha_deg()},
        std::pair{"k", r.mutable_reduced_frequency()},
        std::pair{"amplitude", r.mutable_amplitude_deg()},
        std::pair{"cg", r.mutable_cg_x_fraction()}}) {
    if (auto s = RangeOf(q, key, field); !s.ok()) return ErrorReply(s);
  }
  for (const auto& [key, value] : q) {
    // param.<spec path>_min / _max
    if (key.rfind("param.", 0) != 0) continue;
    const bool is_min = absl::EndsWith(key, "_min");
    if (!is_min && !absl::EndsWith(key, "_max")) {
      return ErrorReply(
          Invalid(key, value, "a param.<path>_min or _max bound"));
    }
    const std::string path = key.substr(6, key.size() - 10);
    double x = 0;
    if (!absl::SimpleAtod(value, &x)) {
      return ErrorReply(Invalid(key, value, "a number"));
    }
    v1::Range& range = (*r.mutable_geometry_parameters())[path];
    is_min ? range.set_min(x) : range.set_max(x);
  }
  const std::set<std::string> known = {
      "family",     "mach_min", "mach_max",      "alpha_min",     "alpha_max",
      "k_min",      "k_max",    "amplitude_min", "amplitude_max", "cg_min",
      "cg_max",     "name",     "method",        "normalization", "page_size",
      "page_token", "quality",  "model",         "time_method",   "sa_comp"};
  for (const auto& [key, value] : q) {
    if (!known.count(key) && key.rfind("param.", 0) != 0) {
      return ErrorReply(absl::InvalidArgumentError(
          absl::StrCat("\"", key.substr(0, 64), "\" is not a filter")));
    }
  }
  for (const std::string& n : All(q, "name")) r.add_names(n);
  for (const std::string& m : All(q, "method")) r.add_methods(m);
  for (const std::string& name : All(q, "quality")) {
    v1::ResultQuality quality;
    if (!v1::ResultQuality_Parse(name, &quality) ||
        quality == v1::RESULT_QUALITY_UNSPECIFIED) {
      return ErrorReply(Invalid("quality", name,
                                "ITERATIONS_CONVERGED or "
                                "ITERATIONS_UNCONVERGED"));
    }
    r.add_qualities(quality);
  }
  for (const std::string& name : All(q, "model")) {
    v1::FlowSpec::Model model;
    if (!v1::FlowSpec::Model_Parse(name, &model) ||
        model == v1::FlowSpec::MODEL_UNSPECIFIED) {
      return ErrorReply(Invalid("model", name, "EULER, LAMINAR or RANS_SA"));
    }
    r.add_flow_models(model);
  }
  for (const std::string& name : All(q, "time_method")) {
    v1::TimeMethod method;
    if (!v1::TimeMethod_Parse(name, &method) ||
        method == v1::TIME_METHOD_UNSPECIFIED) {
      return ErrorReply(
          Invalid("time_method", name, "DUAL_TIME or HARMONIC_BALANCE"));
    }
    r.add_time_methods(method);
  }
  for (const std::string& flag : All(q, "sa_comp")) {
    if (flag != "true" && flag != "false") {
      return ErrorReply(Invalid("sa_comp", flag, "true or false"));
    }
    r.set_sa_compressibility_correction(flag == "true");
  }
  auto normalization = NormalizationOf(q);
  if (!normalization.ok()) return ErrorReply(normalization.status());
  r.set_normalization(*normalization);
  auto size = Unsigned(q, "page_size");
  if (!size.ok()) return ErrorReply(size.status());
  r.set_page_size(*size);
  r.set_page_token(One(q, "page_token"));
  auto page_size = CheckQuery(r);
  if (!page_size.ok()) return ErrorReply(page_size.status());
  auto rows = derivatives_.Query(r, *page_size);
  if (!rows.ok()) return ErrorReply(rows.status());
  return {200, ToJson(*rows)};
}

}  // namespace dynderiv::server
