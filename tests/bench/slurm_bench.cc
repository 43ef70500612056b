// The Slurm executor's costs (issue 19), measured through a real in-process
// dynderivd with executor "slurm": the overhead of one case on its way to
// sbatch (SubmitCase answered, the grid handed over, the job's files
// written, sbatch run and its job id stored), and the samples a second the
// daemon ingests from 8 concurrent workers over loopback gRPC.
//
// Slurm's commands are stand-ins on PATH (a shell sbatch that prints the
// next id), so the figures are the daemon's own; with
// DYNDERIV_BENCH_REAL_SLURM=1 and SLURM_CONF naming a running cluster
// (deploy/slurm/cluster.sh) the real sbatch is used instead.
#include <benchmark/benchmark.h>
#include <grpcpp/grpcpp.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dynderiv/v1/service.grpc.pb.h"
#include "dynderiv/v1/worker.grpc.pb.h"
#include "server/daemon.h"
#include "server/server_log.h"
#include "solver/spec/case_file.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;

bool RealSlurm() {
  const char* real = std::getenv("DYNDERIV_BENCH_REAL_SLURM");
  return real != nullptr && std::string(real) == "1" &&
         std::getenv("SLURM_CONF") != nullptr;
}

// sbatch and squeue stand-ins, first on PATH.
void InstallStandIns(const fs::path& dir) {
  fs::create_directories(dir / "bin");
  const fs::path sbatch = dir / "bin" / "sbatch";
  std::ofstream(sbatch) << "#!/bin/sh\n"
                        << "n=$(cat " << (dir / "next").string()
                        << " 2>/dev/null || echo 1000)\n"
                        << "echo $((n + 1)) > " << (dir / "next").string()
                        << "\necho $n\n";
  const fs::path squeue = dir / "bin" / "squeue";
  std::ofstream(squeue) << "#!/bin/sh\nexit 0\n";
  chmod(sbatch.c_str(), 0755);
  chmod(squeue.c_str(), 0755);
  const std::string path = (dir / "bin").string() + ":" + std::getenv("PATH");
  setenv("PATH", path.c_str(), 1);
}

v1::CaseSpec PitchSpec(int n) {
  auto spec = spec::ParseCaseJson(R"({
    "name": "bench pitch",
    "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                             "chord": 1}},
    "grid": {"axial": 48, "normal": 20, "wall_spacing": 0.01,
             "growth_limit": 1.3, "outer_distance": 4},
    "flow": {"mach": 2}, "reference": {"moment_center": {"x": 0.35}},
    "motion": {"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.2}}})",
                                  "bench");
  spec->mutable_flow()->set_mach(2.0 + 1e-6 * n);
  return *spec;
}

struct SlurmDaemon {
  fs::path dir;
  std::unique_ptr<Daemon> daemon;
  std::unique_ptr<v1::DerivativeService::Stub> stub;
};

SlurmDaemon Start(const std::string& name) {
  SetLogLevel(LogLevel::kWarning);
  SlurmDaemon s;
  s.dir = fs::temp_directory_path() / ("dynderiv_slurm_bench_" + name);
  fs::remove_all(s.dir);
  fs::create_directories(s.dir);
  if (!RealSlurm()) InstallStandIns(s.dir);
  DaemonConfig config;
  config.listen = "127.0.0.1:0";
  config.http = "";
  config.db = (s.dir / "dynderiv.db").string();
  config.data_dir = (s.dir / "data").string();
  config.max_queue = 1'000'000;
  config.executor = "slurm";
  config.slurm.worker_listen = "127.0.0.1:0";
  config.slurm.max_jobs = 100000;
  config.slurm.poll_interval = std::chrono::hours(1);
  auto d = Daemon::Start(config);
  if (!d.ok()) std::abort();
  s.daemon = *std::move(d);
  s.stub = v1::DerivativeService::NewStub(grpc::CreateChannel(
      s.daemon->address(), grpc::InsecureChannelCredentials()));
  return s;
}

std::string Submit(SlurmDaemon& s, int n) {
  v1::SubmitCaseRequest request;
  *request.mutable_spec() = PitchSpec(n);
  v1::SubmitCaseResponse response;
  grpc::ClientContext context;
  if (!s.stub->SubmitCase(&context, request, &response).ok()) std::abort();
  return response.case_().id();
}

// The job's token, once the executor has submitted the job.
std::string WaitForToken(const SlurmDaemon& s, const std::string& id) {
  const fs::path file = s.dir / "data" / "cases" / id / "worker_token";
  for (;;) {
    std::ifstream in(file);
    std::string token;
    if (std::getline(in, token) && token.size() == 64) {
      // Written before sbatch runs: wait for the job id too.
      auto row = s.daemon->cases().Get(std::stoll(id.substr(2)));
      if (row.ok() && row->state() == v1::RUNNING) {
        auto events =
            s.daemon->cases().EventsAfter(std::stoll(id.substr(2)), 0, 100);
        for (const auto& e : *events) {
          if (e.message().find("submitted to Slurm") != std::string::npos) {
            return token;
          }
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void BM_SubmissionOverheadPerCase(benchmark::State& state) {
  SlurmDaemon s = Start("submit");
  int n = 0;
  for (auto _ : state) {
    WaitForToken(s, Submit(s, n++));
  }
  // The time per iteration is the overhead per case.
  state.SetLabel(RealSlurm() ? "real sbatch" : "sbatch stand-in");
}
BENCHMARK(BM_SubmissionOverheadPerCase)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// 8 workers, each sending batches of `range(0)` samples of 24 channels (a
// pitch run's), one call in flight each, as `dynderiv worker` does.
void BM_IngestFrom8Workers(benchmark::State& state) {
  constexpr int kWorkers = 8;
  const int batch = static_cast<int>(state.range(0));
  const int batches = 40;
  SlurmDaemon s = Start("ingest");
  std::vector<std::string> ids, tokens;
  for (int w = 0; w < kWorkers; ++w) ids.push_back(Submit(s, w));
  for (const std::string& id : ids) tokens.push_back(WaitForToken(s, id));
  const std::string address = s.daemon->worker_address();
  std::vector<std::unique_ptr<v1::WorkerService::Stub>> stubs;
  for (int w = 0; w < kWorkers; ++w) {
    stubs.push_back(v1::WorkerService::NewStub(
        grpc::CreateChannel(address, grpc::InsecureChannelCredentials())));
    grpc::ClientContext context;
    context.AddMetadata("authorization", "Bearer " + tokens[w]);
    v1::StartRunRequest start;
    start.set_case_id(ids[w]);
    v1::StartRunResponse run;
    if (!stubs[w]->StartRun(&context, start, &run).ok()) std::abort();
  }
  int64_t samples = 0;
  uint64_t round = 0;
  for (auto _ : state) {
    std::atomic<bool> failed{false};
    std::vector<std::thread> workers;
    for (int w = 0; w < kWorkers; ++w) {
      workers.emplace_back([&, w, first = round] {
        for (int b = 0; b < batches; ++b) {
          v1::ReportRequest r;
          r.set_case_id(ids[w]);
          r.set_sequence(first * batches + b + 1);
          for (int k = 0; k < batch; ++k) {
            v1::WorkerSample* sample = r.add_samples();
            const uint32_t step =
                static_cast<uint32_t>((first * batches + b) * batch + k);
            sample->set_step(step);
            sample->set_t(0.01 * step);
            for (int c = 0; c < 24; ++c) {
              (*sample->mutable_channels())["ch" + std::to_string(c)] =
                  1e-3 * c * step;
            }
          }
          grpc::ClientContext context;
          context.AddMetadata("authorization", "Bearer " + tokens[w]);
          v1::ReportResponse response;
          if (!stubs[w]->Report(&context, r, &response).ok()) failed = true;
        }
      });
    }
    for (auto& t : workers) t.join();
    if (failed) state.SkipWithError("a report was refused");
    samples += int64_t{kWorkers} * batches * batch;
    ++round;
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_IngestFrom8Workers)
    ->Arg(16)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace dynderiv::server

BENCHMARK_MAIN();
