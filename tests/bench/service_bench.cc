// The daemon's throughput and latency (issue: the service): SubmitCase
// latency with 50 concurrent clients over loopback gRPC, the store's sample
// insert rate, and QueryDerivatives latency over 10 000 stored cases.
#include <benchmark/benchmark.h>
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "dynderiv/v1/service.grpc.pb.h"
#include "server/daemon.h"
#include "server/server_log.h"
#include "solver/spec/case_file.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;

// A tiny steady section case: what a submit validates (grid included).
v1::CaseSpec TinySpec(int n) {
  auto spec = spec::ParseCaseJson(R"({
    "name": "bench",
    "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                             "chord": 1}},
    "grid": {"axial": 48, "normal": 20, "wall_spacing": 0.01,
             "growth_limit": 1.3, "outer_distance": 4},
    "flow": {"mach": 2}, "reference": {"moment_center": {"x": 0.35}},
    "motion": {"steady": {}},
    "numerics": {"steady_residual_drop": 1, "steady_max_iterations": 20}})",
                                  "bench");
  spec->mutable_flow()->set_mach(2.0 + 1e-6 * n);
  return *spec;
}

std::unique_ptr<Daemon> StartDaemon(const std::string& name) {
  SetLogLevel(LogLevel::kWarning);
  const fs::path dir = fs::temp_directory_path() / ("dynderiv_bench_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  DaemonConfig config;
  config.listen = "127.0.0.1:0";
  config.http = "";
  config.db = (dir / "dynderiv.db").string();
  config.data_dir = dir.string();
  config.max_queue = 1'000'000;
  auto d = Daemon::Start(config);
  if (!d.ok()) std::abort();
  return *std::move(d);
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

void BM_SubmitLatency50Clients(benchmark::State& state) {
  auto daemon = StartDaemon("submit");
  constexpr int kClients = 50;
  const int per_client = static_cast<int>(state.range(0));
  std::vector<double> latencies;
  int next = 0;
  for (auto _ : state) {
    std::vector<std::vector<double>> per(kClients);
    std::vector<std::thread> clients;
    for (int c = 0; c < kClients; ++c) {
      clients.emplace_back([&, c, base = next] {
        auto stub = v1::DerivativeService::NewStub(grpc::CreateChannel(
            daemon->address(), grpc::InsecureChannelCredentials()));
        for (int n = 0; n < per_client; ++n) {
          v1::SubmitCaseRequest request;
          *request.mutable_spec() = TinySpec(base + c * per_client + n);
          v1::SubmitCaseResponse response;
          grpc::ClientContext context;
          const auto t0 = std::chrono::steady_clock::now();
          const grpc::Status s = stub->SubmitCase(&context, request, &response);
          per[c].push_back(std::chrono::duration<double, std::milli>(
                               std::chrono::steady_clock::now() - t0)
                               .count());
          if (!s.ok()) std::abort();
        }
      });
    }
    for (auto& t : clients) t.join();
    next += kClients * per_client;
    for (auto& v : per) latencies.insert(latencies.end(), v.begin(), v.end());
  }
  state.counters["p50_ms"] = Percentile(latencies, 0.50);
  state.counters["p99_ms"] = Percentile(latencies, 0.99);
  state.counters["submits"] = static_cast<double>(latencies.size());
  state.SetItemsProcessed(static_cast<int64_t>(latencies.size()));
}
BENCHMARK(BM_SubmitLatency50Clients)->Arg(20)->Iterations(1)->UseRealTime();

void BM_SampleInsert(benchmark::State& state) {
  auto daemon = StartDaemon("samples");
  NewCase c;
  c.spec = TinySpec(0);
  c.spec_hash = "bench";
  auto inserted = daemon->cases().Insert(c);
  const int64_t id = std::stoll(inserted->c.id().substr(2));
  const int batch = static_cast<int>(state.range(0));
  int step = 0;
  // The channels of an unsteady run's sample.
  const char* names[] = {"CA",
                         "CD",
                         "CL",
                         "CN",
                         "CY",
                         "Cl",
                         "Cm",
                         "Cn",
                         "alpha_deg",
                         "inner_iterations",
                         "q",
                         "residual",
                         "residual_drop",
                         "theta_deg",
                         "z"};
  for (auto _ : state) {
    std::vector<run::StepSample> samples(batch);
    for (auto& s : samples) {
      s.step = step++;
      s.t = 0.1 * s.step;
      for (const char* n : names) s.channels[n] = 1e-3 * s.step;
    }
    if (!daemon->history().Append(id, samples).ok()) std::abort();
  }
  state.SetItemsProcessed(static_cast<int64_t>(step));
  state.counters["samples_per_s"] =
      benchmark::Counter(step, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SampleInsert)->Arg(1)->Arg(256)->UseRealTime();

// 10 000 succeeded cases of four families over a Mach and CG sweep, 20
// derivatives each (4 names x 5 methods), stored once for the queries.
Daemon& Database10k() {
  static std::unique_ptr<Daemon> daemon = [] {
    auto d = StartDaemon("query");
    const char* methods[] = {"integral", "fft", "czt", "phase", "regression"};
    const char* names[] = {"Cm_alpha", "CN_alpha", "Cm_q_plus_alphadot",
                           "CN_q_plus_alphadot"};
    for (int n = 0; n < 10'000; ++n) {
      NewCase c;
      c.spec = TinySpec(n);
      c.spec_hash = std::to_string(n);
      c.index.family = static_cast<v1::GeometryFamily>(1 + n % 4);
      c.index.mach = 1.5 + 0.01 * (n % 300);
      c.index.cg_x_fraction = 0.4 + 0.001 * (n % 300);
      c.index.reduced_frequency = 0.1;
      c.index.geometry_parameters["ogive_cylinder.total_length_calibers"] =
          n % 8 < 4 ? 5 : 9;
      auto inserted = d->cases().Insert(c);
      v1::GetDerivativesResponse r;
      for (const char* m : methods) {
        for (const char* name : names) {
          auto* x = r.add_derivatives();
          x->set_name(name);
          x->set_method(m);
          x->set_value(-0.001 * n);
        }
      }
      if (!d->cases().Succeed(std::stoll(inserted->c.id().substr(2)), r).ok())
        std::abort();
    }
    return d;
  }();
  return *daemon;
}

void BM_QueryDerivatives10kCases(benchmark::State& state) {
  Daemon& daemon = Database10k();
  auto stub = v1::DerivativeService::NewStub(grpc::CreateChannel(
      daemon.address(), grpc::InsecureChannelCredentials()));
  v1::QueryDerivativesRequest request;
  // One family's pitch damping by one method over a Mach window: the
  // derivative-vs-CG plot of the web report.
  request.set_geometry_family(v1::OGIVE_CYLINDER);
  request.mutable_mach()->set_min(2.4);
  request.mutable_mach()->set_max(2.6);
  request.add_names("Cm_q_plus_alphadot");
  request.add_methods("integral");
  if (state.range(0) == 1) {
    (*request.mutable_geometry_parameters())
        ["ogive_cylinder.total_length_calibers"]
            .set_min(9);
  }
  size_t rows = 0;
  for (auto _ : state) {
    v1::QueryDerivativesResponse response;
    grpc::ClientContext context;
    if (!stub->QueryDerivatives(&context, request, &response).ok())
      std::abort();
    rows = response.rows_size();
  }
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_QueryDerivatives10kCases)
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dynderiv::server

BENCHMARK_MAIN();
