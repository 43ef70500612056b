#include "client/remote_commands.h"

#include <google/protobuf/util/json_util.h>
#include <grpcpp/impl/client_unary_call.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "client/case_tables.h"
#include "client/case_watch.h"
#include "client/grid_upload.h"
#include "client/option_hints.h"
#include "dynderiv/v1/wire_compat.pb.h"
#include "solver/spec/case_file.h"

namespace dynderiv::client {
namespace {

std::string RequestId() {
  std::random_device device;
  return absl::StrFormat("cli-%08x%08x%08x", device(), device(), device());
}

// "lo:hi", "lo:", ":hi" or "x" (= x:x) into a Range; INVALID naming `flag`.
bool ParseRange(const std::string& text, const std::string& flag,
                v1::Range* range, std::ostream& err) {
  if (text.empty()) return true;
  std::vector<std::string> parts = absl::StrSplit(text, ':');
  if (parts.size() == 1) parts.push_back(parts[0]);
  double lo = 0, hi = 0;
  if (parts.size() != 2 ||
      (!parts[0].empty() && !absl::SimpleAtod(parts[0], &lo)) ||
      (!parts[1].empty() && !absl::SimpleAtod(parts[1], &hi))) {
    err << "dynderiv query: " << flag << " \"" << text
        << "\" is not a range (lo:hi, lo:, :hi or one number)\n";
    return false;
  }
  if (!parts[0].empty()) range->set_min(lo);
  if (!parts[1].empty()) range->set_max(hi);
  return true;
}

int Finish(const grpc::Status& status, const std::string& command,
           std::ostream& err) {
  return status.ok() ? kExitOk : ReportRpcError(status, command, err);
}

int Health(ServerConnection& connection, bool json, std::ostream& out,
           std::ostream& err) {
  // grpc.health.v1.Health/Check through the wire-compatible messages.
  static const grpc::internal::RpcMethod kCheck(
      "/grpc.health.v1.Health/Check", grpc::internal::RpcMethod::NORMAL_RPC);
  v1::HealthCheckRequest request;
  request.set_service("dynderiv.v1.DerivativeService");
  v1::HealthCheckResponse response;
  auto context = connection.Context();
  const grpc::Status status =
      grpc::internal::BlockingUnaryCall<v1::HealthCheckRequest,
                                        v1::HealthCheckResponse>(
          &connection.channel(), kCheck, context.get(), request, &response);
  if (!status.ok()) return ReportRpcError(status, "health", err);
  const std::string name =
      v1::HealthCheckResponse::ServingStatus_Name(response.status());
  if (json) {
    out << "{\"address\": \"" << connection.address() << "\", \"status\": \""
        << name << "\"}\n";
  } else {
    out << connection.address() << " " << name << "\n";
  }
  return response.status() == v1::HealthCheckResponse::SERVING
             ? kExitOk
             : kExitNotServing;
}

void PrintGrid(const v1::Grid& g, std::ostream& out) {
  out << absl::StrFormat("%s  %-6s %4d block(s) %9d cells %11d bytes  %s",
                         g.sha256(), v1::GridFormat_Name(g.format()),
                         g.blocks(), g.cells(), g.size_bytes(), g.name());
  if (g.owners_size() > 1 || (g.owners_size() == 1 && g.existing())) {
    out << "  (owners: " << absl::StrJoin(g.owners(), ", ") << ")";
  }
  out << "\n";
}

}  // namespace

int RemoteCommands::Grids(ServerConnection& connection, bool json,
                          std::ostream& out, std::ostream& err) {
  if (grids_upload_->parsed()) {
    v1::Grid grid;
    const grpc::Status s = UploadGridFile(connection, grid_file_,
                                          GuessGridFormat(grid_file_), &grid);
    if (!s.ok()) return ReportRpcError(s, "grids upload", err);
    if (json) {
      out << ToJson(grid) << "\n";
    } else {
      PrintGrid(grid, out);
    }
    return kExitOk;
  }
  if (grids_show_->parsed()) {
    v1::GetGridRequest request;
    request.set_sha256(sha256_);
    v1::Grid grid;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().GetGrid(context.get(), request, &grid);
    if (!s.ok()) return ReportRpcError(s, "grids show", err);
    if (json) {
      out << ToJson(grid) << "\n";
    } else {
      PrintGrid(grid, out);
    }
    return kExitOk;
  }
  if (grids_delete_->parsed()) {
    v1::DeleteGridRequest request;
    request.set_sha256(sha256_);
    v1::DeleteGridResponse response;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().DeleteGrid(context.get(), request, &response);
    if (!s.ok()) return ReportRpcError(s, "grids delete", err);
    if (json) {
      out << ToJson(response) << "\n";
    } else {
      out << sha256_
          << (response.removed() ? " deleted"
                                 : " no longer yours (other owners keep it)")
          << "\n";
    }
    return kExitOk;
  }
  v1::ListGridsResponse response;
  auto context = connection.Context();
  const grpc::Status s = connection.stub().ListGrids(
      context.get(), v1::ListGridsRequest(), &response);
  if (!s.ok()) return ReportRpcError(s, "grids", err);
  if (json) {
    out << ToJson(response) << "\n";
  } else {
    for (const v1::Grid& g : response.grids()) PrintGrid(g, out);
  }
  return kExitOk;
}

RemoteCommands::RemoteCommands(CLI::App& app) {
  // The connection flags are accepted before the subcommand too
  // (`dynderiv --server ADDR submit …`), into the same settings.
  AddConnectionFlags(app, connection_);
  auto add = [&](const char* name, const char* help) {
    CLI::App* cmd = app.add_subcommand(name, help);
    AddConnectionFlags(*cmd, connection_);
    return cmd;
  };
  submit_ = add("submit", "Queue cases on dynderivd");
  submit_->add_option("cases", case_files_, "Case files (JSON CaseSpec)")
      ->required()
      ->check(CLI::ExistingFile);
  submit_->add_option("--priority", priority_,
                      "-100..100; higher runs first (default 0)");
  submit_->add_option("--tag", tags_, "Add a tag (repeatable)");
  submit_->add_flag("--wait", wait_, "Watch each case to its end");
  submit_->add_flag("--force", force_,
                    "Queue even if an identical spec was submitted before");
  submit_
      ->add_option("--grid", grid_file_,
                   "Upload this grid file (CGNS, or Plot3D with the case's "
                   "grid.boundaries) and run the cases on it; without it, a "
                   "grid.cgns_file or grid.plot3d_file the case names is "
                   "uploaded")
      ->check(CLI::ExistingFile);
  submit_->footer(
      "Examples:\n"
      "  dynderiv submit cases/demo.json --wait\n"
      "  dynderiv submit case.json --grid wing.cgns --wait\n"
      "  dynderiv submit cases/sections/*.json --tag sweep --priority 10\n"
      "  dynderiv submit case.json --server cfd1:50051 --token \"$TOKEN\" "
      "--tls-ca ca.pem");

  list_ = add("list", "List cases");
  list_
      ->add_option("--state", states_,
                   "QUEUED, RUNNING, SUCCEEDED, FAILED or CANCELLED "
                   "(repeatable)")
      ->type_name(ChoiceValue(EnumWords(v1::CaseState_descriptor())));
  list_->add_option("--tag", tags_, "Only cases with this tag (repeatable)");
  list_->add_option("--name", name_contains_, "Name contains this text");
  list_->add_option("--limit", limit_,
                    "At most this many (1..1000, default 50)");
  list_->footer(
      "Examples:\n"
      "  dynderiv list --state RUNNING --state QUEUED\n"
      "  dynderiv list --tag sweep --name cone --limit 200 --json");

  show_ = add("show", "Show one case: state, times, progress, spec");
  show_->add_option("id", id_, "Case id (c-NNNNNN)")->required();
  show_->footer(
      "Examples:\n"
      "  dynderiv show c-000012\n"
      "  dynderiv show c-000012 --json");

  watch_ = add("watch", "Follow a case's progress to its end, then results");
  watch_->add_option("id", id_, "Case id")->required();
  watch_->add_option("--after", after_,
                     "Resume after this event sequence number");
  watch_->footer(
      "Examples:\n"
      "  dynderiv watch c-000012\n"
      "  dynderiv watch c-000012 --after 40 --json");

  cancel_ = add("cancel", "Cancel a queued or running case");
  cancel_->add_option("id", id_, "Case id")->required();
  cancel_->footer("Examples:\n  dynderiv cancel c-000012");

  results_ = add("results", "The derivatives of a finished case");
  results_->add_option("id", id_, "Case id")->required();
  results_
      ->add_option("--normalization", normalization_,
                   "Rate derivatives per q*L/V (L/V) or q*L/2V (L/2V)")
      ->type_name(ChoiceValue({"L/V", "L/2V"}));
  results_->footer(
      "Examples:\n"
      "  dynderiv results c-000012\n"
      "  dynderiv results c-000012 --normalization L/2V --json");

  history_ = add("history", "The time history of a case");
  history_->add_option("id", id_, "Case id")->required();
  history_
      ->add_option("--channels", channels_,
                   "Channels (t, alpha_deg, Cm, ...; default all)")
      ->delimiter(',');
  history_->add_option("--stride", stride_, "Every N-th step");
  history_->add_flag("--csv", csv_, "CSV (default: aligned columns)");
  history_->footer(
      "Examples:\n"
      "  dynderiv history c-000012 --channels t,alpha_deg,Cm --csv > h.csv\n"
      "  dynderiv history c-000012 --stride 8");

  query_ = add("query", "Search the derivative database");
  query_
      ->add_option("--family", family_,
                   "SHARP_CONE, BLUNT_CONE, OGIVE_CYLINDER, PROFILE or "
                   "SECTION")
      ->type_name(ChoiceValue(EnumWords(v1::GeometryFamily_descriptor())));
  query_->add_option("--mach", mach_, "Range lo:hi (either end may be open)");
  query_->add_option("--alpha", alpha_, "Mean incidence range, degrees");
  query_->add_option("--k", k_, "Reduced frequency range");
  query_->add_option("--amplitude", amplitude_, "Amplitude range, degrees");
  query_->add_option("--cg", cg_, "Moment-centre x / length range");
  query_->add_option("--param", parameters_,
                     "Geometry parameter range, e.g. "
                     "ogive_cylinder.total_length_calibers=9 (repeatable)");
  query_->add_option("--name", names_, "Derivative name (repeatable)");
  query_->add_option("--method", methods_, "Method key (repeatable)");
  query_
      ->add_option("--model", models_,
                   "Flow model EULER, LAMINAR or RANS_SA (repeatable)")
      ->type_name(ChoiceValue({"EULER", "LAMINAR", "RANS_SA"}));
  query_
      ->add_option("--time-method", time_methods_,
                   "Time method DUAL_TIME or HARMONIC_BALANCE (repeatable)")
      ->type_name(ChoiceValue({"DUAL_TIME", "HARMONIC_BALANCE"}));
  query_
      ->add_option("--sa-comp", sa_comp_,
                   "true: only RANS_SA with Spalart's compressibility "
                   "correction; false: only the cases without it")
      ->type_name(ChoiceValue({"true", "false"}));
  query_->add_flag("--converged-only", converged_only_,
                   "Only results whose iterations converged (quality "
                   "ITERATIONS_CONVERGED)");
  query_->add_option("--normalization", normalization_, "L/V or L/2V")
      ->type_name(ChoiceValue({"L/V", "L/2V"}));
  query_->add_option("--limit", limit_, "At most this many rows (default 50)");
  query_->footer(
      "Examples:\n"
      "  dynderiv query --family OGIVE_CYLINDER --mach 2.4:2.6 --name "
      "Cm_q_plus_alphadot\n"
      "  dynderiv query --family SECTION --cg 0.3:0.4 --k 0.2 --method "
      "integral --converged-only --json\n"
      "  dynderiv query --param ogive_cylinder.total_length_calibers=9 --mach "
      "2: --normalization L/2V --limit 500");

  grids_ = add("grids", "Your grids uploaded to the daemon (list by default)");
  grids_upload_ = grids_->add_subcommand("upload", "Upload a grid file");
  grids_upload_->add_option("file", grid_file_, "CGNS or Plot3D file")
      ->required()
      ->check(CLI::ExistingFile);
  grids_show_ = grids_->add_subcommand("show", "One grid of yours");
  grids_show_->add_option("sha256", sha256_, "The grid's SHA-256")->required();
  grids_delete_ = grids_->add_subcommand(
      "delete", "Drop your grid (the file goes with its last owner)");
  grids_delete_->add_option("sha256", sha256_, "The grid's SHA-256")
      ->required();
  for (CLI::App* sub : {grids_upload_, grids_show_, grids_delete_}) {
    AddConnectionFlags(*sub, connection_);
  }
  grids_->footer(
      "Examples:\n"
      "  dynderiv grids\n"
      "  dynderiv grids upload wing.cgns --json\n"
      "  dynderiv grids delete 3f5a…(64 hex digits)");

  health_ = add("health", "Ask the daemon whether it is serving");
  health_->footer(
      "Examples:\n"
      "  dynderiv health\n"
      "  dynderiv health --server cfd1:50051 --tls-ca ca.pem --json");
}

int RemoteCommands::RunParsed(std::ostream& out, std::ostream& err) {
  ServerConnection connection(connection_);
  const bool json = connection_.json;
  v1::Normalization normalization = v1::L_OVER_V;
  if (normalization_ == "L/2V") {
    normalization = v1::L_OVER_2V;
  } else if (normalization_ != "L/V") {
    err << "dynderiv: --normalization \"" << normalization_
        << "\" is not L/V or L/2V\n";
    return kExitBadRequest;
  }

  if (submit_->parsed()) {
    int worst = kExitOk;
    std::vector<std::string> ids;
    std::map<std::string, v1::Grid> uploaded;
    for (const std::string& file : case_files_) {
      auto spec = spec::ReadCaseFile(file);
      if (!spec.ok()) {
        err << "dynderiv submit: " << spec.status().message() << "\n";
        return kExitBadRequest;
      }
      for (const std::string& t : tags_) spec->add_tags(t);
      if (const grpc::Status s = UseUploadedGrid(
              connection, grid_file_,
              std::filesystem::path(file).parent_path().string(), *spec,
              uploaded, err);
          !s.ok()) {
        err << file << ":\n";
        return ReportRpcError(s, "submit", err);
      }
      v1::SubmitCaseRequest request;
      *request.mutable_spec() = *spec;
      request.set_priority(priority_);
      request.set_force(force_);
      request.set_request_id(RequestId());
      v1::SubmitCaseResponse response;
      auto context = connection.Context();
      const grpc::Status s =
          connection.stub().SubmitCase(context.get(), request, &response);
      if (!s.ok()) {
        err << file << ":\n";
        return ReportRpcError(s, "submit", err);
      }
      ids.push_back(response.case_().id());
      if (json) {
        out << ToJson(response) << "\n";
      } else {
        out << absl::StrFormat("%s %-9s %s%s\n", response.case_().id(),
                               v1::CaseState_Name(response.case_().state()),
                               response.case_().spec().name(),
                               response.existing()
                                   ? "  (existing case: same request or spec)"
                                   : "");
      }
    }
    if (!wait_) return kExitOk;
    for (const std::string& id : ids) {
      worst = std::max(worst, WatchCase(connection, id, 0, json, out, err));
    }
    return worst;
  }
  if (list_->parsed()) {
    v1::ListCasesRequest request;
    for (const std::string& s : states_) {
      v1::CaseState state;
      if (!v1::CaseState_Parse(s, &state) ||
          state == v1::CASE_STATE_UNSPECIFIED) {
        err << "dynderiv list: --state \"" << s
            << "\" is not QUEUED, RUNNING, SUCCEEDED, FAILED or CANCELLED\n";
        return kExitBadRequest;
      }
      request.add_states(state);
    }
    for (const std::string& t : tags_) request.add_tags(t);
    request.set_name_contains(name_contains_);
    request.set_page_size(limit_);
    v1::ListCasesResponse response;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().ListCases(context.get(), request, &response);
    if (!s.ok()) return ReportRpcError(s, "list", err);
    if (json) {
      out << ToJson(response) << "\n";
    } else {
      PrintCaseTable(response, out);
    }
    return kExitOk;
  }
  if (show_->parsed()) {
    v1::GetCaseRequest request;
    request.set_id(id_);
    v1::Case c;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().GetCase(context.get(), request, &c);
    if (!s.ok()) return ReportRpcError(s, "show", err);
    if (json) {
      out << ToJson(c) << "\n";
    } else {
      PrintCase(c, out);
      out << "  spec\n" << ToJson(c.spec()) << "\n";
    }
    return kExitOk;
  }
  if (watch_->parsed()) {
    return WatchCase(connection, id_, after_, json, out, err);
  }
  if (cancel_->parsed()) {
    v1::CancelCaseRequest request;
    request.set_id(id_);
    v1::Case c;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().CancelCase(context.get(), request, &c);
    if (!s.ok()) return ReportRpcError(s, "cancel", err);
    if (json) {
      out << ToJson(c) << "\n";
    } else {
      out << c.id() << " " << v1::CaseState_Name(c.state())
          << (c.state() == v1::RUNNING ? " (stops at its next step)" : "")
          << "\n";
    }
    return kExitOk;
  }
  if (results_->parsed()) {
    v1::GetDerivativesRequest request;
    request.set_case_id(id_);
    request.set_normalization(normalization);
    v1::GetDerivativesResponse response;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().GetDerivatives(context.get(), request, &response);
    if (!s.ok()) return ReportRpcError(s, "results", err);
    if (json) {
      out << ToJson(response) << "\n";
    } else {
      PrintDerivatives(response, out);
    }
    return kExitOk;
  }
  if (history_->parsed()) {
    v1::GetTimeHistoryRequest request;
    request.set_case_id(id_);
    for (const std::string& c : channels_) request.add_channels(c);
    request.set_stride(stride_);
    auto context = connection.Context();
    auto reader = connection.stub().GetTimeHistory(context.get(), request);
    v1::TimeHistoryChunk chunk;
    bool header = false;
    const char* sep = csv_ ? "," : " ";
    while (reader->Read(&chunk)) {
      if (json) {
        out << ToJson(chunk) << "\n";
        continue;
      }
      if (!header) {
        out << (csv_ ? "step" : absl::StrFormat("%8s", "step"));
        for (const auto& c : chunk.channels()) {
          out << sep << (csv_ ? c.name() : absl::StrFormat("%16s", c.name()));
        }
        out << "\n";
        header = true;
      }
      for (int n = 0; n < chunk.steps_size(); ++n) {
        out << (csv_ ? absl::StrCat(chunk.steps(n))
                     : absl::StrFormat("%8d", chunk.steps(n)));
        for (const auto& c : chunk.channels()) {
          out << sep
              << (csv_ ? absl::StrFormat("%.17g", c.values(n))
                       : absl::StrFormat("%16.9g", c.values(n)));
        }
        out << "\n";
      }
    }
    return Finish(reader->Finish(), "history", err);
  }
  if (query_->parsed()) {
    v1::QueryDerivativesRequest request;
    if (!family_.empty()) {
      v1::GeometryFamily family;
      if (!v1::GeometryFamily_Parse(family_, &family)) {
        err << "dynderiv query: --family \"" << family_
            << "\" is not SHARP_CONE, BLUNT_CONE, OGIVE_CYLINDER, PROFILE or "
               "SECTION\n";
        return kExitBadRequest;
      }
      request.set_geometry_family(family);
    }
    if (!ParseRange(mach_, "--mach", request.mutable_mach(), err) ||
        !ParseRange(alpha_, "--alpha", request.mutable_alpha_deg(), err) ||
        !ParseRange(k_, "--k", request.mutable_reduced_frequency(), err) ||
        !ParseRange(amplitude_, "--amplitude", request.mutable_amplitude_deg(),
                    err) ||
        !ParseRange(cg_, "--cg", request.mutable_cg_x_fraction(), err)) {
      return kExitBadRequest;
    }
    for (const std::string& p : parameters_) {
      const size_t eq = p.find('=');
      if (eq == std::string::npos) {
        err << "dynderiv query: --param \"" << p
            << "\" is not name=range (e.g. ogive_cylinder.total_length_"
               "calibers=9)\n";
        return kExitBadRequest;
      }
      v1::Range range;
      if (!ParseRange(p.substr(eq + 1), "--param", &range, err)) {
        return kExitBadRequest;
      }
      (*request.mutable_geometry_parameters())[p.substr(0, eq)] = range;
    }
    for (const std::string& n : names_) request.add_names(n);
    for (const std::string& m : methods_) request.add_methods(m);
    if (converged_only_) request.add_qualities(v1::ITERATIONS_CONVERGED);
    for (const std::string& m : models_) {
      v1::FlowSpec::Model model;
      if (!v1::FlowSpec::Model_Parse(m, &model) ||
          model == v1::FlowSpec::MODEL_UNSPECIFIED) {
        err << "dynderiv query: --model \"" << m
            << "\" is not EULER, LAMINAR or RANS_SA\n";
        return kExitBadRequest;
      }
      request.add_flow_models(model);
    }
    for (const std::string& m : time_methods_) {
      v1::TimeMethod method;
      if (!v1::TimeMethod_Parse(m, &method) ||
          method == v1::TIME_METHOD_UNSPECIFIED) {
        err << "dynderiv query: --time-method \"" << m
            << "\" is not DUAL_TIME or HARMONIC_BALANCE\n";
        return kExitBadRequest;
      }
      request.add_time_methods(method);
    }
    if (!sa_comp_.empty()) {
      if (sa_comp_ != "true" && sa_comp_ != "false") {
        err << "dynderiv query: --sa-comp \"" << sa_comp_
            << "\" is not true or false\n";
        return kExitBadRequest;
      }
      request.set_sa_compressibility_correction(sa_comp_ == "true");
    }
    request.set_normalization(normalization);
    request.set_page_size(limit_);
    v1::QueryDerivativesResponse response;
    auto context = connection.Context();
    const grpc::Status s =
        connection.stub().QueryDerivatives(context.get(), request, &response);
    if (!s.ok()) return ReportRpcError(s, "query", err);
    if (json) {
      out << ToJson(response) << "\n";
    } else {
      PrintQueryRows(response, out);
    }
    return kExitOk;
  }
  if (grids_->parsed()) return Grids(connection, json, out, err);
  if (health_->parsed()) return Health(connection, json, out, err);
  return -1;
}

}  // namespace dynderiv::client
