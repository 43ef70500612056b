#include "client/case_watch.h"

#include <google/protobuf/util/json_util.h>
#include <unistd.h>

#include <algorithm>
#include <thread>

#include "absl/strings/str_format.h"
#include "client/case_tables.h"

namespace dynderiv::client {
namespace {

std::string Bar(double percent) {
  const int width = 24;
  const int filled =
      std::clamp(static_cast<int>(percent / 100.0 * width + 0.5), 0, width);
  return std::string(filled, '#') + std::string(width - filled, '-');
}

std::string Eta(double seconds) {
  if (seconds < 0) return "?";
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600) return absl::StrFormat("%dh%02dm", s / 3600, s / 60 % 60);
  if (s >= 60) return absl::StrFormat("%dm%02ds", s / 60, s % 60);
  return absl::StrFormat("%ds", s);
}

// The derivative a person watches: pitch damping if identified, else the
// first one, from the first method.
std::string Estimate(const v1::GetDerivativesResponse& d) {
  if (d.derivatives().empty()) return "";
  const v1::Derivative* pick = &d.derivatives(0);
  for (const auto& x : d.derivatives()) {
    if (x.method() == d.derivatives(0).method() &&
        x.name() == "Cm_q_plus_alphadot") {
      pick = &x;
    }
  }
  return absl::StrFormat("  %s %.5g (%s)", pick->name(), pick->value(),
                         pick->method());
}

}  // namespace

int WatchCase(ServerConnection& connection, const std::string& id,
              uint64_t after_sequence, bool json, std::ostream& out,
              std::ostream& err) {
  const bool tty = isatty(STDERR_FILENO) == 1;
  uint64_t cursor = after_sequence;
  v1::CaseState state = v1::CASE_STATE_UNSPECIFIED;
  std::string estimate;
  int last_decile = -1;
  int reconnects = 0;
  for (;;) {
    auto context = connection.Context(/*deadline=*/false);
    v1::WatchCaseRequest request;
    request.set_id(id);
    request.set_after_sequence(cursor);
    auto reader = connection.stub().WatchCase(context.get(), request);
    v1::CaseEvent event;
    while (reader->Read(&event)) {
      reconnects = 0;
      cursor = event.sequence();
      if (json) {
        std::string line;
        (void)google::protobuf::util::MessageToJsonString(event, &line);
        out << line << "\n" << std::flush;
      }
      if (event.has_state()) {
        state = event.state();
        if (!json) {
          err << (tty ? "\r\33[K" : "") << id << " "
              << v1::CaseState_Name(state) << "\n";
        }
      } else if (event.has_derivatives()) {
        estimate = Estimate(event.derivatives());
      } else if (event.has_message() && !json) {
        err << (tty ? "\r\33[K" : "") << id << ": " << event.message() << "\n";
      } else if (event.has_progress() && !json) {
        const v1::Progress& p = event.progress();
        const auto it = p.coefficients().find("residual");
        const double residual = it == p.coefficients().end() ? 0.0 : it->second;
        // Before the first physical step: the steady start's iterations.
        const std::string line =
            p.total_steps() == 0
                ? absl::StrFormat(
                      "%s steady solve: iteration %d  residual %.2e", id,
                      p.inner_iterations(), residual)
                : absl::StrFormat(
                      "%s [%s] %5.1f%%  step %d/%d  cycle %d  residual "
                      "%.2e%s  ETA <= %s",
                      id, Bar(p.percent()), p.percent(), p.step(),
                      p.total_steps(), p.cycle(), residual, estimate,
                      Eta(p.eta_seconds()));
        // Without a terminal, one line per tenth of the run.
        const int decile = static_cast<int>(p.percent() / 10.0);
        if (tty) {
          err << "\r\33[K" << line << std::flush;
        } else if (decile != last_decile) {
          err << line << "\n";
          last_decile = decile;
        }
      }
    }
    const grpc::Status status = reader->Finish();
    if (status.ok()) break;
    // A daemon restart or a network blip: resume after the last event.
    if (status.error_code() == grpc::StatusCode::UNAVAILABLE &&
        ++reconnects <= 30) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      continue;
    }
    return ReportRpcError(status, "watch", err);
  }
  if (!json) {
    auto context = connection.Context();
    v1::GetCaseRequest get;
    get.set_id(id);
    v1::Case c;
    const grpc::Status got = connection.stub().GetCase(context.get(), get, &c);
    if (!got.ok()) return ReportRpcError(got, "watch", err);
    state = c.state();
    if (!c.error().empty()) err << id << ": " << c.error() << "\n";
    if (state == v1::SUCCEEDED) {
      auto dcontext = connection.Context();
      v1::GetDerivativesRequest request;
      request.set_case_id(id);
      v1::GetDerivativesResponse derivatives;
      const grpc::Status s = connection.stub().GetDerivatives(
          dcontext.get(), request, &derivatives);
      if (!s.ok()) return ReportRpcError(s, "watch", err);
      PrintDerivatives(derivatives, out);
    }
  }
  if (state == v1::FAILED) return kExitCaseFailed;
  if (state == v1::CANCELLED) return kExitCancelled;
  return kExitOk;
}

}  // namespace dynderiv::client
