#include "server/daemon_config.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "server/server_log.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

using nlohmann::json;

absl::StatusOr<std::string> ReadText(const std::string& path,
                                     const std::string& what) {
  std::ifstream in(path);
  if (!in)
    return absl::NotFoundError(
        absl::StrCat(what, " ", path, ": cannot be read"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Typed access that names the key on a mismatch.
class Reader {
 public:
  Reader(const std::string& file) : file_(file) {}
  absl::Status status() const { return status_; }

  void Keys(const json& object, const std::string& where,
            const std::vector<std::string>& known) {
    if (!status_.ok()) return;
    if (!object.is_object()) {
      Fail(where.empty() ? "the top level" : where, "must be an object");
      return;
    }
    for (const auto& [key, value] : object.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        Fail(Path(where, key), absl::StrCat("is not a known key (known: ",
                                            absl::StrJoin(known, ", "), ")"));
        return;
      }
    }
  }
  void String(const json& o, const std::string& where, const char* key,
              std::string& out) {
    if (!status_.ok() || !o.contains(key)) return;
    if (!o[key].is_string()) return Fail(Path(where, key), "must be a string");
    out = o[key].get<std::string>();
  }
  void Bool(const json& o, const std::string& where, const char* key,
            bool& out) {
    if (!status_.ok() || !o.contains(key)) return;
    if (!o[key].is_boolean())
      return Fail(Path(where, key), "must be true or false");
    out = o[key].get<bool>();
  }
  template <typename T>
  void Number(const json& o, const std::string& where, const char* key,
              T& out) {
    if (!status_.ok() || !o.contains(key)) return;
    const json& v = o[key];
    if (std::is_integral_v<T> ? !v.is_number_integer() : !v.is_number()) {
      return Fail(Path(where, key), std::is_integral_v<T> ? "must be an integer"
                                                          : "must be a number");
    }
    out = v.get<T>();
  }
  void Fail(const std::string& key, absl::string_view problem) {
    if (status_.ok()) {
      status_ = absl::InvalidArgumentError(
          absl::StrCat(file_, ": ", key, " ", problem));
    }
  }

 private:
  static std::string Path(const std::string& where, const std::string& key) {
    return where.empty() ? key : absl::StrCat(where, ".", key);
  }
  std::string file_;
  absl::Status status_;
};

}  // namespace

const char* RoleName(Role role) {
  switch (role) {
    case Role::kRead:
      return "read";
    case Role::kSubmit:
      return "submit";
    case Role::kAdmin:
      return "admin";
  }
  return "?";
}

absl::StatusOr<DaemonConfig> LoadDaemonConfig(const std::string& path) {
  ASSIGN_OR_RETURN(auto text, ReadText(path, "config file"));
  json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not valid JSON"));
  }
  DaemonConfig c;
  Reader r(path);
  r.Keys(doc, "",
         {"listen", "http", "web_root", "chart_js", "reference_dir", "db",
          "data_dir", "workers", "threads_per_case", "allow_remote",
          "log_level", "tls", "tokens", "limits", "executor", "slurm"});
  r.String(doc, "", "listen", c.listen);
  r.String(doc, "", "http", c.http);
  r.String(doc, "", "web_root", c.web_root);
  r.String(doc, "", "chart_js", c.chart_js);
  r.String(doc, "", "reference_dir", c.reference_dir);
  r.String(doc, "", "db", c.db);
  r.String(doc, "", "data_dir", c.data_dir);
  r.Number(doc, "", "workers", c.workers);
  r.Number(doc, "", "threads_per_case", c.threads_per_case);
  r.Bool(doc, "", "allow_remote", c.allow_remote);
  r.String(doc, "", "log_level", c.log_level);
  r.String(doc, "", "executor", c.executor);
  if (doc.is_object() && doc.contains("slurm")) {
    const json& sl = doc["slurm"];
    SlurmOptions& o = c.slurm;
    r.Keys(sl, "slurm",
           {"partition", "account", "qos", "sbatch_args", "cpus_per_task",
            "time_limit", "retry_limit", "requeue_on_external_cancel",
            "poll_interval_s", "max_jobs", "worker_command", "worker_listen",
            "worker_address", "worker_tls_ca", "report_grace_s"});
    r.String(sl, "slurm", "partition", o.partition);
    r.String(sl, "slurm", "account", o.account);
    r.String(sl, "slurm", "qos", o.qos);
    if (r.status().ok() && sl.contains("sbatch_args")) {
      const json& a = sl["sbatch_args"];
      if (!a.is_array()) r.Fail("slurm.sbatch_args", "must be an array");
      for (size_t i = 0; r.status().ok() && i < a.size(); ++i) {
        if (!a[i].is_string()) {
          r.Fail(absl::StrCat("slurm.sbatch_args[", i, "]"),
                 "must be a string");
        } else {
          o.extra_sbatch_args.push_back(a[i].get<std::string>());
        }
      }
    }
    r.Number(sl, "slurm", "cpus_per_task", o.cpus_per_task);
    r.Number(sl, "slurm", "retry_limit", o.retry_limit);
    r.Bool(sl, "slurm", "requeue_on_external_cancel",
           o.requeue_on_external_cancel);
    double poll_s = o.poll_interval.count() / 1000.0;
    r.Number(sl, "slurm", "poll_interval_s", poll_s);
    o.poll_interval = std::chrono::milliseconds(
        static_cast<int64_t>(std::max(0.0, poll_s) * 1000.0));
    r.Number(sl, "slurm", "max_jobs", o.max_jobs);
    r.String(sl, "slurm", "worker_command", o.worker_command);
    r.String(sl, "slurm", "worker_listen", o.worker_listen);
    r.String(sl, "slurm", "worker_address", o.worker_address);
    r.String(sl, "slurm", "worker_tls_ca", o.worker_tls_ca);
    int64_t grace_s = o.report_grace.count();
    r.Number(sl, "slurm", "report_grace_s", grace_s);
    o.report_grace = std::chrono::seconds(grace_s);
    if (r.status().ok() && sl.contains("time_limit")) {
      const json& t = sl["time_limit"];
      const std::string where = "slurm.time_limit";
      r.Keys(t, where,
             {"min_minutes", "max_minutes", "seconds_per_cell_iteration",
              "safety_factor"});
      r.Number(t, where, "min_minutes", o.time_limit.min_minutes);
      r.Number(t, where, "max_minutes", o.time_limit.max_minutes);
      r.Number(t, where, "seconds_per_cell_iteration",
               o.time_limit.seconds_per_cell_iteration);
      r.Number(t, where, "safety_factor", o.time_limit.safety_factor);
    }
  }
  if (doc.is_object() && doc.contains("tls")) {
    r.Keys(doc["tls"], "tls", {"cert", "key"});
    r.String(doc["tls"], "tls", "cert", c.tls_cert);
    r.String(doc["tls"], "tls", "key", c.tls_key);
  }
  if (doc.is_object() && doc.contains("limits")) {
    const json& l = doc["limits"];
    r.Keys(l, "limits",
           {"max_queue", "max_cells", "max_steps", "max_request_bytes",
            "max_grid_bytes"});
    r.Number(l, "limits", "max_queue", c.max_queue);
    r.Number(l, "limits", "max_cells", c.limits.max_cells);
    r.Number(l, "limits", "max_steps", c.limits.max_steps);
    r.Number(l, "limits", "max_request_bytes", c.max_request_bytes);
    r.Number(l, "limits", "max_grid_bytes", c.limits.max_grid_bytes);
  }
  if (doc.is_object() && doc.contains("tokens")) {
    if (!doc["tokens"].is_array()) r.Fail("tokens", "must be an array");
    for (size_t i = 0; r.status().ok() && i < doc["tokens"].size(); ++i) {
      const json& t = doc["tokens"][i];
      const std::string where = absl::StrCat("tokens[", i, "]");
      r.Keys(t, where, {"name", "token", "token_file", "role"});
      TokenEntry entry;
      std::string role = "read", file;
      r.String(t, where, "name", entry.name);
      r.String(t, where, "token", entry.token);
      r.String(t, where, "token_file", file);
      r.String(t, where, "role", role);
      if (!r.status().ok()) break;
      if (!file.empty()) {
        ASSIGN_OR_RETURN(auto secret,
                         ReadText(file, absl::StrCat(where, ".token_file")));
        entry.token = std::string(absl::StripAsciiWhitespace(secret));
      }
      if (entry.name.empty()) r.Fail(where + ".name", "must be set");
      if (entry.token.size() < 16) {
        r.Fail(where,
               "needs a token (or token_file) of at least 16 characters");
      }
      if (role == "read") {
        entry.role = Role::kRead;
      } else if (role == "submit") {
        entry.role = Role::kSubmit;
      } else if (role == "admin") {
        entry.role = Role::kAdmin;
      } else {
        r.Fail(where + ".role",
               absl::StrCat("= \"", role.substr(0, 32),
                            "\" is not one of read, submit, admin"));
      }
      c.tokens.push_back(std::move(entry));
    }
  }
  if (!r.status().ok()) return r.status();
  return c;
}

bool IsLoopbackAddress(const std::string& address) {
  if (absl::StartsWith(address, "unix:")) return true;
  std::string host = address;
  if (absl::StartsWith(address, "[")) {
    host = address.substr(1, address.find(']') - 1);
  } else if (auto colon = address.rfind(':'); colon != std::string::npos) {
    host = address.substr(0, colon);
  }
  return host == "localhost" || host == "::1" || absl::StartsWith(host, "127.");
}

namespace {

absl::Status ValidateSlurmOptions(const DaemonConfig& c) {
  auto invalid = [](auto... parts) {
    return absl::InvalidArgumentError(absl::StrCat("slurm.", parts...));
  };
  const SlurmOptions& o = c.slurm;
  if (o.cpus_per_task < 1 || o.cpus_per_task > 256) {
    return invalid("cpus_per_task = ", o.cpus_per_task, " is outside [1, 256]");
  }
  if (o.retry_limit < 0 || o.retry_limit > 100) {
    return invalid("retry_limit = ", o.retry_limit, " is outside [0, 100]");
  }
  if (o.poll_interval < std::chrono::milliseconds(100) ||
      o.poll_interval > std::chrono::hours(1)) {
    return invalid("poll_interval_s = ", o.poll_interval.count() / 1000.0,
                   " is outside [0.1, 3600]");
  }
  if (o.max_jobs < 1 || o.max_jobs > 100000) {
    return invalid("max_jobs = ", o.max_jobs, " is outside [1, 100000]");
  }
  if (o.report_grace < std::chrono::seconds(1) ||
      o.report_grace > std::chrono::hours(24)) {
    return invalid("report_grace_s = ", o.report_grace.count(),
                   " is outside [1, 86400]");
  }
  const TimeLimitPolicy& t = o.time_limit;
  if (t.min_minutes < 1 || t.max_minutes < t.min_minutes ||
      t.max_minutes > 525600) {
    return invalid("time_limit: min_minutes = ", t.min_minutes,
                   " and max_minutes = ", t.max_minutes,
                   " must satisfy 1 <= min_minutes <= max_minutes <= 525600");
  }
  if (!(t.seconds_per_cell_iteration > 0) || t.seconds_per_cell_iteration > 1) {
    return invalid("time_limit.seconds_per_cell_iteration = ",
                   t.seconds_per_cell_iteration, " is outside (0, 1]");
  }
  if (!(t.safety_factor >= 1) || t.safety_factor > 100) {
    return invalid("time_limit.safety_factor = ", t.safety_factor,
                   " is outside [1, 100]");
  }
  if (o.worker_command.empty()) {
    return invalid("worker_command must name the dynderiv CLI on the nodes");
  }
  if (o.worker_listen.empty()) {
    return invalid("worker_listen must name an address");
  }
  if (!IsLoopbackAddress(o.worker_listen) && !c.allow_remote) {
    return invalid("worker_listen = ", o.worker_listen,
                   " is not loopback; pass --allow-remote (or "
                   "\"allow_remote\": true) to let cluster nodes reach it");
  }
  if (c.data_dir.empty()) {
    return absl::InvalidArgumentError(
        "data_dir must name the directory shared with the cluster nodes");
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateDaemonConfig(const DaemonConfig& c) {
  auto invalid = [](auto... parts) {
    return absl::InvalidArgumentError(absl::StrCat(parts...));
  };
  if (auto level = ParseLogLevel(c.log_level); !level.ok()) {
    return level.status();
  }
  if (c.workers < 1 || c.workers > 64) {
    return invalid("workers = ", c.workers, " is outside [1, 64]");
  }
  if (c.threads_per_case < 1 || c.threads_per_case > 256) {
    return invalid("threads_per_case = ", c.threads_per_case,
                   " is outside [1, 256]");
  }
  if (c.max_queue < 1 || c.max_queue > 1'000'000) {
    return invalid("limits.max_queue = ", c.max_queue,
                   " is outside [1, 1000000]");
  }
  if (c.limits.max_cells < 1000) {
    return invalid("limits.max_cells = ", c.limits.max_cells,
                   " must be at least 1000");
  }
  if (c.limits.max_steps < 16) {
    return invalid("limits.max_steps = ", c.limits.max_steps,
                   " must be at least 16");
  }
  if (c.max_request_bytes < 4096 || c.max_request_bytes > (int64_t{1} << 30)) {
    return invalid("limits.max_request_bytes = ", c.max_request_bytes,
                   " is outside [4096, 2^30]");
  }
  if (c.limits.max_grid_bytes < 1024 ||
      c.limits.max_grid_bytes > (int64_t{1} << 36)) {
    return invalid("limits.max_grid_bytes = ", c.limits.max_grid_bytes,
                   " is outside [1024, 2^36]");
  }
  if (c.db.empty()) return invalid("db must name a database file");
  if (c.tls_cert.empty() != c.tls_key.empty()) {
    return invalid("tls needs both cert and key (PEM files), or neither");
  }
  for (const std::string* address : {&c.listen, &c.http}) {
    if (address->empty() || IsLoopbackAddress(*address)) continue;
    if (!c.allow_remote) {
      return invalid("listen address ", *address,
                     " is not loopback; pass --allow-remote (or "
                     "\"allow_remote\": true) to serve other machines");
    }
    if (c.tokens.empty()) {
      return invalid("listening on ", *address,
                     " beyond loopback needs bearer tokens in the config "
                     "(tokens); refusing to serve other machines "
                     "unauthenticated");
    }
  }
  if (c.listen.empty()) return invalid("listen must name an address");
  if (c.executor != "local" && c.executor != "slurm") {
    return invalid("executor = \"", c.executor.substr(0, 32),
                   "\" is not one of local, slurm");
  }
  if (c.executor == "slurm") RETURN_IF_ERROR(ValidateSlurmOptions(c));
  for (size_t i = 0; i < c.tokens.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (c.tokens[i].token == c.tokens[j].token) {
        return invalid("tokens[", i, "] and tokens[", j,
                       "] have the same token");
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::server
