#include "server/derivative_store.h"

#include <google/protobuf/util/time_util.h>

#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "server/case_id.h"
#include "solver/ident/derivative.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

using google::protobuf::util::TimeUtil;

constexpr const char* kDerivativeColumns =
    "d.id, d.name, d.method, d.value, d.std_error, d.is_rate, "
    "d.reference_length, d.reference_area, d.moment_center_x, "
    "d.moment_center_y, d.moment_center_z, d.spec_hash, d.solver_version, "
    "d.grid_cells, d.cycles_used, d.time, d.case_id, d.quality, d.solves, "
    "d.unconverged_solves";
constexpr int kDerivativeColumnCount = 20;

ident::Normalization ToIdent(v1::Normalization n) {
  return n == v1::L_OVER_2V ? ident::Normalization::kLOver2V
                            : ident::Normalization::kLOverV;
}

// A stored value and error (per L/V) in `to`, through the solver's own
// conversion: the one place a stored derivative is converted.
ident::IdentifiedDerivative Converted(double value, double std_error,
                                      bool is_rate, v1::Normalization to) {
  ident::IdentifiedDerivative d;
  d.value = value;
  d.std_error = std_error;
  d.is_rate = is_rate;
  d.normalization = ident::Normalization::kLOverV;
  return ident::ToNormalization(d, ToIdent(to));
}

// The derivative under `stmt` (columns kDerivativeColumns).
v1::Derivative ReadDerivative(const Statement& stmt, v1::Normalization to) {
  v1::Derivative d;
  const bool is_rate = stmt.Int(5) != 0;
  const ident::IdentifiedDerivative value =
      Converted(stmt.Double(3), stmt.Double(4), is_rate, to);
  d.set_name(stmt.Text(1));
  d.set_method(stmt.Text(2));
  d.set_value(value.value);
  d.set_std_error(value.std_error);
  d.set_is_rate(is_rate);
  d.set_normalization(to == v1::L_OVER_2V ? v1::L_OVER_2V : v1::L_OVER_V);
  d.set_reference_length(stmt.Double(6));
  d.set_reference_area(stmt.Double(7));
  d.mutable_moment_center()->set_x(stmt.Double(8));
  d.mutable_moment_center()->set_y(stmt.Double(9));
  d.mutable_moment_center()->set_z(stmt.Double(10));
  v1::Provenance* p = d.mutable_provenance();
  p->set_case_id(FormatCaseId(stmt.Int(16)));
  p->set_spec_hash(stmt.Text(11));
  p->set_solver_version(stmt.Text(12));
  p->set_grid_cells(static_cast<uint64_t>(stmt.Int(13)));
  p->set_cycles_used(static_cast<uint32_t>(stmt.Int(14)));
  *p->mutable_time() = TimeUtil::NanosecondsToTimestamp(
      static_cast<int64_t>(stmt.Double(15) * 1e9));
  const int64_t quality = stmt.Int(17);
  p->set_quality(v1::ResultQuality_IsValid(static_cast<int>(quality))
                     ? static_cast<v1::ResultQuality>(quality)
                     : v1::RESULT_QUALITY_UNSPECIFIED);
  p->set_solves(static_cast<uint32_t>(stmt.Int(18)));
  p->set_unconverged_solves(static_cast<uint32_t>(stmt.Int(19)));
  return d;
}

// Appends "AND column >= ? AND column <= ?" for the set bounds of `range`.
void AddRange(const v1::Range& range, const char* column, std::string& sql,
              std::vector<double>& values) {
  if (range.has_min()) {
    absl::StrAppend(&sql, " AND ", column, " >= ?");
    values.push_back(range.min());
  }
  if (range.has_max()) {
    absl::StrAppend(&sql, " AND ", column, " <= ?");
    values.push_back(range.max());
  }
}

}  // namespace

absl::Status WriteDerivatives(Database& db, int64_t case_id,
                              const v1::GetDerivativesResponse& response) {
  ASSIGN_OR_RETURN(auto clear,
                   db.Prepare("DELETE FROM derivatives WHERE case_id = ?"));
  clear->Bind(1, case_id);
  RETURN_IF_ERROR(clear->Run());
  for (const v1::Derivative& d : response.derivatives()) {
    // One convention in the store; conversion happens on the way out.
    if (d.is_rate() && d.normalization() == v1::L_OVER_2V) {
      return absl::InvalidArgumentError(absl::StrCat(
          "derivative ", d.name(), " (", d.method(),
          ") is per L/2V; the store keeps rate derivatives per L/V"));
    }
    auto insert = db.Prepare(
        "INSERT INTO derivatives (case_id, name, method, value, std_error, "
        "is_rate, reference_length, reference_area, moment_center_x, "
        "moment_center_y, moment_center_z, spec_hash, solver_version, "
        "grid_cells, cycles_used, time, quality, solves, unconverged_solves) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!insert.ok()) return insert.status();
    const v1::Provenance& p = d.provenance();
    (*insert)
        ->Bind(1, case_id)
        .Bind(2, d.name())
        .Bind(3, d.method())
        .Bind(4, d.value())
        .Bind(5, d.std_error())
        .Bind(6, int64_t{d.is_rate()})
        .Bind(7, d.reference_length())
        .Bind(8, d.reference_area())
        .Bind(9, d.moment_center().x())
        .Bind(10, d.moment_center().y())
        .Bind(11, d.moment_center().z())
        .Bind(12, p.spec_hash())
        .Bind(13, p.solver_version())
        .Bind(14, static_cast<int64_t>(p.grid_cells()))
        .Bind(15, int64_t{p.cycles_used()})
        .Bind(16, TimeUtil::TimestampToNanoseconds(p.time()) * 1e-9)
        .Bind(17, int64_t{p.quality()})
        .Bind(18, int64_t{p.solves()})
        .Bind(19, int64_t{p.unconverged_solves()});
    RETURN_IF_ERROR((*insert)->Run());
  }
  v1::GetDerivativesResponse summary = response;
  summary.clear_derivatives();
  const std::string bytes = summary.SerializeAsString();
  ASSIGN_OR_RETURN(auto update,
                   db.Prepare("UPDATE cases SET result = ? WHERE id = ?"));
  update->BindBlob(1, bytes.data(), bytes.size()).Bind(2, case_id);
  return update->Run();
}

absl::StatusOr<v1::GetDerivativesResponse> DerivativeStore::Get(
    int64_t case_id, v1::Normalization normalization) {
  v1::GetDerivativesResponse response;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto summary,
                     db.Prepare("SELECT result FROM cases WHERE id = ?"));
    summary->Bind(1, case_id);
    ASSIGN_OR_RETURN(auto row, summary->Step());
    if (!row) {
      return absl::NotFoundError(
          absl::StrCat("case ", FormatCaseId(case_id), " does not exist"));
    }
    if (!summary->IsNull(0) && !response.ParseFromString(summary->Blob(0))) {
      return absl::DataLossError(absl::StrCat("case ", FormatCaseId(case_id),
                                              ": stored result unreadable"));
    }
    auto stmt = db.Prepare(absl::StrCat("SELECT ", kDerivativeColumns,
                                        " FROM derivatives d WHERE "
                                        "d.case_id = ? ORDER BY d.id"));
    if (!stmt.ok()) return stmt.status();
    (*stmt)->Bind(1, case_id);
    for (;;) {
      ASSIGN_OR_RETURN(auto r, (*stmt)->Step());
      if (!r) break;
      *response.add_derivatives() = ReadDerivative(**stmt, normalization);
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return response;
}

absl::StatusOr<std::map<int64_t, DerivativeStore::Headline>>
DerivativeStore::Headlines(const std::vector<int64_t>& case_ids) {
  std::map<int64_t, Headline> out;
  if (case_ids.empty()) return out;
  std::string marks;
  for (size_t n = 0; n < case_ids.size(); ++n) marks += n == 0 ? "?" : ", ?";
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    auto stmt = db.Prepare(absl::StrCat(
        "SELECT d.case_id, d.method, d.value, d.std_error FROM derivatives d "
        "WHERE d.case_id IN (",
        marks,
        ") AND d.name = 'Cm_q_plus_alphadot' AND d.method = (SELECT "
        "f.method FROM derivatives f WHERE f.case_id = d.case_id ORDER BY "
        "f.id LIMIT 1) ORDER BY d.id"));
    if (!stmt.ok()) return stmt.status();
    for (size_t n = 0; n < case_ids.size(); ++n) {
      (*stmt)->Bind(int(n) + 1, case_ids[n]);
    }
    for (;;) {
      ASSIGN_OR_RETURN(auto r, (*stmt)->Step());
      if (!r) break;
      // Rates are stored per q·Lref/V: the headline's normalization.
      out.emplace(
          (*stmt)->Int(0),
          Headline{(*stmt)->Text(1), (*stmt)->Double(2), (*stmt)->Double(3)});
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return out;
}

absl::StatusOr<v1::QueryDerivativesResponse> DerivativeStore::Query(
    const v1::QueryDerivativesRequest& r, uint32_t page_size) {
  int64_t after = 0;
  if (!r.page_token().empty() && !absl::SimpleAtoi(r.page_token(), &after)) {
    return InvalidField("page_token",
                        absl::StrCat("\"", r.page_token().substr(0, 64), "\""),
                        "a token from a previous QueryDerivatives response");
  }
  // The SQL varies with the filters present; every value is bound.
  std::string sql = absl::StrCat(
      "SELECT ", kDerivativeColumns,
      ", c.mach, c.alpha_deg, c.reduced_frequency, c.amplitude_deg, "
      "c.cg_x_fraction, c.name, c.flow_model, c.time_method, "
      "c.sa_compressibility FROM derivatives "
      "d JOIN cases c "
      "ON c.id = "
      "d.case_id WHERE d.id > ?");
  std::vector<double> numbers;
  if (r.geometry_family() != v1::GEOMETRY_FAMILY_UNSPECIFIED) {
    sql += " AND c.geometry_family = ?";
    numbers.push_back(r.geometry_family());
  }
  AddRange(r.mach(), "c.mach", sql, numbers);
  AddRange(r.alpha_deg(), "c.alpha_deg", sql, numbers);
  AddRange(r.reduced_frequency(), "c.reduced_frequency", sql, numbers);
  AddRange(r.amplitude_deg(), "c.amplitude_deg", sql, numbers);
  AddRange(r.cg_x_fraction(), "c.cg_x_fraction", sql, numbers);
  std::vector<std::string> texts;
  std::vector<int64_t> numbers_after;  // bound after the texts
  // Geometry parameters: each an EXISTS over the case's parameter rows.
  // Their names and bounds bind in order: name first, then the bounds.
  std::vector<std::pair<std::string, std::vector<double>>> parameters;
  for (const auto& [name, range] : r.geometry_parameters()) {
    std::string clause =
        " AND EXISTS (SELECT 1 FROM geometry_parameters g WHERE g.case_id = "
        "c.id AND g.name = ?";
    std::vector<double> bounds;
    AddRange(range, "g.value", clause, bounds);
    sql += clause + ")";
    parameters.emplace_back(name, std::move(bounds));
  }
  // column IN (?, …) for a repeated filter, its values bound as `out`.
  auto add_in = [&](const auto& list, const char* column, auto& out) {
    if (list.empty()) return;
    absl::StrAppend(&sql, " AND ", column, " IN (");
    for (int i = 0; i < list.size(); ++i) sql += i ? ", ?" : "?";
    sql += ")";
    for (const auto& v : list) out.push_back(v);
  };
  add_in(r.names(), "d.name", texts);
  add_in(r.methods(), "d.method", texts);
  add_in(r.qualities(), "d.quality", numbers_after);
  add_in(r.flow_models(), "c.flow_model", numbers_after);
  add_in(r.time_methods(), "c.time_method", numbers_after);
  if (r.has_sa_compressibility_correction()) {
    sql += " AND c.sa_compressibility = ?";
    numbers_after.push_back(r.sa_compressibility_correction() ? 1 : 0);
  }
  sql += " ORDER BY d.id LIMIT ?";

  v1::QueryDerivativesResponse response;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto stmt, db.Prepare(sql));
    Statement& st = *stmt;
    int n = 1;
    st.Bind(n++, after);
    for (double v : numbers) st.Bind(n++, v);
    for (const auto& [name, bounds] : parameters) {
      st.Bind(n++, name);
      for (double v : bounds) st.Bind(n++, v);
    }
    for (const std::string& v : texts) st.Bind(n++, v);
    for (int64_t v : numbers_after) st.Bind(n++, v);
    st.Bind(n++, int64_t{page_size} + 1);
    int64_t last_id = 0;
    for (;;) {
      ASSIGN_OR_RETURN(auto row, st.Step());
      if (!row) break;
      if (response.rows_size() == static_cast<int>(page_size)) {
        response.set_next_page_token(absl::StrCat(last_id));
        break;
      }
      last_id = st.Int(0);
      auto* out = response.add_rows();
      *out->mutable_derivative() = ReadDerivative(st, r.normalization());
      const int c = kDerivativeColumnCount;
      out->set_mach(st.Double(c));
      out->set_alpha_deg(st.Double(c + 1));
      out->set_reduced_frequency(st.Double(c + 2));
      out->set_amplitude_deg(st.Double(c + 3));
      out->set_cg_x_fraction(st.Double(c + 4));
      out->set_case_name(st.Text(c + 5));
      out->set_flow_model(static_cast<v1::FlowSpec::Model>(st.Int(c + 6)));
      out->set_time_method(static_cast<v1::TimeMethod>(st.Int(c + 7)));
      out->set_sa_compressibility_correction(st.Int(c + 8) != 0);
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return response;
}

}  // namespace dynderiv::server
