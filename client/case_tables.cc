#include "client/case_tables.h"

#include <ctime>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace dynderiv::client {

std::string FormatTime(const google::protobuf::Timestamp& t) {
  if (t.seconds() == 0 && t.nanos() == 0) return "-";
  const std::time_t seconds = static_cast<std::time_t>(t.seconds());
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", &utc);
  return text;
}

void PrintCaseTable(const v1::ListCasesResponse& cases, std::ostream& out) {
  if (cases.cases().empty()) {
    out << "no cases match\n";
    return;
  }
  out << absl::StrFormat("%-10s %-10s %6s %4s %-20s %-12s %s\n", "id", "state",
                         "done", "prio", "submitted (UTC)", "owner", "name");
  for (const v1::Case& c : cases.cases()) {
    out << absl::StrFormat(
        "%-10s %-10s %5.1f%% %4d %-20s %-12s %s\n", c.id(),
        v1::CaseState_Name(c.state()),
        c.state() == v1::SUCCEEDED ? 100.0 : c.progress().percent(),
        c.priority(), FormatTime(c.submit_time()), c.owner(), c.spec().name());
  }
  if (!cases.next_page_token().empty()) {
    out << "(more: --limit, or --json for the page token)\n";
  }
}

void PrintCase(const v1::Case& c, std::ostream& out) {
  out << absl::StrFormat("%s  %s\n", c.id(), c.spec().name());
  out << absl::StrFormat("  state      %s\n", v1::CaseState_Name(c.state()));
  if (!c.error().empty()) out << "  reason     " << c.error() << "\n";
  out << absl::StrFormat("  owner      %s, priority %d, tags %s\n", c.owner(),
                         c.priority(),
                         c.tags().empty() ? "-" : absl::StrJoin(c.tags(), ","));
  out << "  submitted  " << FormatTime(c.submit_time()) << "\n"
      << "  started    " << FormatTime(c.start_time()) << "\n"
      << "  finished   " << FormatTime(c.end_time()) << "\n";
  const v1::Progress& p = c.progress();
  if (p.total_steps() > 0 || p.inner_iterations() > 0) {
    out << absl::StrFormat(
        "  progress   %.1f%%, step %d/%d, cycle %d, inner residual drop %.2f "
        "in %d iterations\n",
        p.percent(), p.step(), p.total_steps(), p.cycle(),
        p.inner_residual_drop(), p.inner_iterations());
  }
  out << "  spec hash  " << c.spec_hash() << "\n";
}

namespace {

// "!" marks a result whose iterations did not converge (see the legend).
const char* QualityMark(const v1::Derivative& d) {
  return d.provenance().quality() == v1::ITERATIONS_UNCONVERGED ? "!" : " ";
}

void PrintQualityLegend(bool any_unconverged, std::ostream& out) {
  if (any_unconverged) {
    out << "! iterations unconverged: more than 1 % of the physical steps "
           "stopped short of numerics.inner_residual_drop\n";
  }
}

}  // namespace

void PrintDerivatives(const v1::GetDerivativesResponse& d, std::ostream& out) {
  if (d.derivatives().empty()) {
    out << "no derivatives stored (the case has not succeeded)\n";
    return;
  }
  out << absl::StrFormat("%-22s %-14s %14s  %11s  %s\n", "derivative", "method",
                         "value", "std_error", "per");
  bool unconverged = false;
  for (const v1::Derivative& x : d.derivatives()) {
    out << absl::StrFormat(
        "%-22s %-14s %14.6f%s %11.2e  %s\n", x.name(), x.method(), x.value(),
        QualityMark(x), x.std_error(),
        x.normalization() == v1::L_OVER_2V ? "q*L/2V" : "q*L/V");
    unconverged = unconverged || *QualityMark(x) == '!';
  }
  PrintQualityLegend(unconverged, out);
  out << absl::StrFormat("frequency %.6g, cycles used %d\n", d.frequency(),
                         d.cycles_used());
  for (const std::string& w : d.warnings()) out << "warning: " << w << "\n";
}

void PrintQueryRows(const v1::QueryDerivativesResponse& rows,
                    std::ostream& out) {
  if (rows.rows().empty()) {
    out << "no derivatives match\n";
    return;
  }
  out << absl::StrFormat(
      "%-10s %-22s %-13s %-7s %-4s %12s  %10s %6s %6s %6s %7s  %s\n", "case",
      "derivative", "method", "model", "time", "value", "std_error", "mach",
      "k", "amp", "cg_x/L", "name");
  bool unconverged = false;
  for (const auto& r : rows.rows()) {
    const v1::Derivative& d = r.derivative();
    out << absl::StrFormat(
        "%-10s %-22s %-13s %-7s %-4s %12.6f%s %10.2e %6.3g %6.3g %6.3g %7.4f  "
        "%s\n",
        d.provenance().case_id(), d.name(), d.method(),
        // SA-comp fills the column as RANS_SA does.
        r.sa_compressibility_correction()
            ? std::string("SA-comp")
            : v1::FlowSpec::Model_Name(r.flow_model()),
        r.time_method() == v1::HARMONIC_BALANCE ? "HB" : "DT", d.value(),
        QualityMark(d), d.std_error(), r.mach(), r.reduced_frequency(),
        r.amplitude_deg(), r.cg_x_fraction(), r.case_name());
    unconverged = unconverged || *QualityMark(d) == '!';
  }
  PrintQualityLegend(unconverged, out);
  if (!rows.next_page_token().empty()) {
    out << "(more rows: narrow the query, or --json for the page token)\n";
  }
}

}  // namespace dynderiv::client
