// The Slurm executor's policy against a scripted cluster: job files and
// names, resubmission up to the retry limit, cancels from either side,
// worker tokens, idempotent reports and adoption after a restart. The real
// cluster is tests/e2e/slurm_e2e_test.py.
#include "server/slurm_executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "server/case_id.h"
#include "tests/server/server_test_support.h"

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Jobs as the test says they are; every submission and cancel recorded.
class ScriptedSlurm : public SlurmClient {
 public:
  absl::StatusOr<std::string> Submit(const SlurmJobRequest& job) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (refuse_) return absl::InvalidArgumentError("sbatch: invalid partition");
    submitted_.push_back(job);
    const std::string id = std::to_string(100 + submitted_.size());
    states_[id] = {"PENDING", "Priority"};
    return id;
  }
  absl::StatusOr<std::map<std::string, SlurmJobState>> Query(
      const std::vector<std::string>& ids) override {
    std::lock_guard<std::mutex> lock(mu_);
    ++queries_;
    std::map<std::string, SlurmJobState> out;
    for (const std::string& id : ids) {
      auto it = states_.find(id);
      if (it != states_.end()) out[id] = it->second;
    }
    return out;
  }
  absl::Status Cancel(const std::string& id) override {
    std::lock_guard<std::mutex> lock(mu_);
    cancelled_.push_back(id);
    states_[id] = {"CANCELLED", ""};
    return absl::OkStatus();
  }

  void Set(const std::string& id, SlurmJobState s) {
    std::lock_guard<std::mutex> lock(mu_);
    states_[id] = std::move(s);
  }
  void Forget(const std::string& id) {
    std::lock_guard<std::mutex> lock(mu_);
    states_.erase(id);
  }
  std::vector<SlurmJobRequest> submitted() {
    std::lock_guard<std::mutex> lock(mu_);
    return submitted_;
  }
  std::vector<std::string> cancelled() {
    std::lock_guard<std::mutex> lock(mu_);
    return cancelled_;
  }
  void refuse() { refuse_ = true; }

 private:
  std::mutex mu_;
  std::vector<SlurmJobRequest> submitted_;
  std::map<std::string, SlurmJobState> states_;
  std::vector<std::string> cancelled_;
  int queries_ = 0;
  bool refuse_ = false;
};

class SlurmExecutorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = test::FreshDatabasePath("dynderiv_slurm_");
    data_dir_ = path_.string() + ".data";
    std::filesystem::remove_all(data_dir_);
    auto pool = ConnectionPool::Open(path_.string());
    ASSERT_TRUE(pool.ok()) << pool.status();
    pool_ = *std::move(pool);
    cases_ = std::make_unique<CaseStore>(*pool_);
    history_ = std::make_unique<HistoryStore>(*pool_);
    jobs_ = std::make_unique<ClusterJobStore>(*pool_);
    options_.data_dir = data_dir_;
    options_.worker_address = "127.0.0.1:1";
    options_.worker_command = "/opt/dynderiv/bin/dynderiv";
    options_.retry_limit = 1;
    // The test polls (PollNow); the monitor never does on its own.
    options_.poll_interval = std::chrono::hours(1);
  }
  void TearDown() override {
    executor_.reset();
    std::filesystem::remove_all(data_dir_);
  }

  SlurmExecutor& Start() {
    executor_ = std::make_unique<SlurmExecutor>(
        *queue_, *cases_, *history_, *jobs_, hub_, prepared_, slurm_, options_);
    executor_->Start();
    return *executor_;
  }

  // A queued demo case; its id.
  int64_t Queue(const std::string& hash = "h1") {
    NewCase c;
    c.spec = test::DemoSpec();
    c.spec_hash = hash;
    c.owner = "alice";
    auto inserted = cases_->Insert(c);
    EXPECT_TRUE(inserted.ok()) << inserted.status();
    auto id = ParseCaseId(inserted->c.id(), "id");
    queue_->Push(*id, 0);
    return *id;
  }

  // Until n jobs are submitted and `followed` of them followed by this
  // executor (sbatch has answered and the job is recorded: its worker may
  // call from then on).
  void WaitForSubmissions(size_t n, size_t followed = 0) {
    if (followed == 0) followed = n;
    for (int i = 0; i < 500 && (slurm_.submitted().size() < n ||
                                executor_->running() < followed);
         ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(slurm_.submitted().size(), n);
    ASSERT_EQ(executor_->running(), followed);
  }

  v1::Case Get(int64_t id) {
    auto c = cases_->Get(id);
    EXPECT_TRUE(c.ok()) << c.status();
    return *c;
  }

  std::string Token(int64_t id) {
    std::ifstream in(std::filesystem::path(data_dir_) / "cases" /
                     FormatCaseId(id) / "worker_token");
    std::string token;
    std::getline(in, token);
    return token;
  }

  std::vector<std::string> Messages(int64_t id) {
    std::vector<std::string> out;
    auto events = cases_->EventsAfter(id, 0, 1000);
    EXPECT_TRUE(events.ok());
    for (const auto& e : *events) {
      if (e.has_message()) out.push_back(e.message());
    }
    return out;
  }

  static v1::ReportRequest Report(int64_t id, uint64_t sequence,
                                  std::vector<int> steps) {
    v1::ReportRequest r;
    r.set_case_id(FormatCaseId(id));
    r.set_sequence(sequence);
    for (int step : steps) {
      v1::WorkerSample* s = r.add_samples();
      s->set_step(step);
      s->set_t(0.1 * step);
      (*s->mutable_channels())["Cm"] = -0.01 * step;
    }
    return r;
  }

  std::filesystem::path path_;
  std::string data_dir_;
  std::unique_ptr<ConnectionPool> pool_;
  std::unique_ptr<CaseStore> cases_;
  std::unique_ptr<HistoryStore> history_;
  std::unique_ptr<ClusterJobStore> jobs_;
  std::unique_ptr<CaseQueue> queue_ = std::make_unique<CaseQueue>(16);
  EventHub hub_;
  PreparedCases prepared_{8, 10'000'000};
  ScriptedSlurm slurm_;
  SlurmOptions options_;
  std::unique_ptr<SlurmExecutor> executor_;
};

TEST_F(SlurmExecutorTest, AQueuedCaseBecomesAJobNamedForIt) {
  options_.worker_tls_ca = "/shared/ca.pem";
  Start();
  const int64_t id = Queue();
  WaitForSubmissions(1);
  const SlurmJobRequest job = slurm_.submitted()[0];
  EXPECT_THAT(job.name, StartsWith("dynderiv-c-000001-"));
  EXPECT_EQ(job.cpus, 1);
  EXPECT_GE(job.time_limit_minutes, options_.time_limit.min_minutes);
  EXPECT_LE(job.time_limit_minutes, options_.time_limit.max_minutes);
  EXPECT_EQ(Get(id).state(), v1::RUNNING);
  // The script runs the worker with the job's token, readable by its
  // owner alone.
  std::ifstream script(job.script_path);
  std::string text((std::istreambuf_iterator<char>(script)), {});
  EXPECT_THAT(text, HasSubstr("'/opt/dynderiv/bin/dynderiv' worker --daemon "
                              "'127.0.0.1:1' --case c-000001"));
  EXPECT_THAT(text, HasSubstr("--tls-ca '/shared/ca.pem'"));
  struct stat st;
  const std::string token_file =
      (std::filesystem::path(job.work_dir) / "worker_token").string();
  ASSERT_EQ(stat(token_file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(Token(id).size(), 64u);
  auto row = jobs_->Get(id);
  ASSERT_TRUE(row.ok() && row->has_value());
  EXPECT_EQ((*row)->job_id, "101");
  EXPECT_EQ((*row)->attempt, 1);
  EXPECT_NE((*row)->token_digest, Token(id));  // only a digest is kept
}

TEST_F(SlurmExecutorTest, ADeadJobIsSubmittedAgainUntilTheRetryLimit) {
  SlurmExecutor& executor = Start();
  const int64_t id = Queue();
  WaitForSubmissions(1);
  slurm_.Set("101", {"RUNNING", ""});
  executor.PollNow();
  EXPECT_EQ(slurm_.submitted().size(), 1u);  // running: left alone
  slurm_.Set("101", {"TIMEOUT", "TimeLimit"});
  executor.PollNow();
  ASSERT_EQ(slurm_.submitted().size(), 2u);
  EXPECT_EQ(Get(id).state(), v1::RUNNING);
  EXPECT_THAT(Messages(id).back(),
              HasSubstr("attempt 2 of 2, after Slurm job 101 ended TIMEOUT "
                        "(TimeLimit)"));
  // A job Slurm no longer knows has died too; the retries are spent.
  slurm_.Forget("102");
  executor.PollNow();
  EXPECT_EQ(slurm_.submitted().size(), 2u);
  const v1::Case failed = Get(id);
  EXPECT_EQ(failed.state(), v1::FAILED);
  EXPECT_THAT(failed.error(), HasSubstr("Slurm job 102 ended UNKNOWN"));
  EXPECT_THAT(failed.error(), HasSubstr("no retries left"));
  EXPECT_FALSE(jobs_->Get(id)->has_value());
}

TEST_F(SlurmExecutorTest, AScancelFromOutsideCancelsOrRequeuesByPolicy) {
  SlurmExecutor& executor = Start();
  const int64_t a = Queue("h1");
  WaitForSubmissions(1);
  slurm_.Set("101", {"CANCELLED", ""});
  executor.PollNow();
  EXPECT_EQ(Get(a).state(), v1::CANCELLED);
  EXPECT_THAT(Get(a).error(), HasSubstr("cancelled outside dynderivd"));

  executor_.reset();
  options_.requeue_on_external_cancel = true;
  queue_ = std::make_unique<CaseQueue>(16);
  SlurmExecutor& requeuing = Start();
  const int64_t b = Queue("h2");
  WaitForSubmissions(2, 1);
  slurm_.Set("102", {"CANCELLED", ""});
  requeuing.PollNow();
  EXPECT_EQ(slurm_.submitted().size(), 3u);
  EXPECT_EQ(Get(b).state(), v1::RUNNING);
}

TEST_F(SlurmExecutorTest, ACancelThroughTheDaemonScancelsTheJob) {
  SlurmExecutor& executor = Start();
  const int64_t id = Queue();
  WaitForSubmissions(1);
  const std::string token = Token(id);
  EXPECT_TRUE(executor.Cancel(id, "cancelled by alice"));
  EXPECT_EQ(slurm_.cancelled(), std::vector<std::string>{"101"});
  EXPECT_EQ(Get(id).state(), v1::CANCELLED);
  EXPECT_EQ(Get(id).error(), "cancelled by alice");
  // Its worker is stopped at its next report.
  EXPECT_TRUE(absl::IsFailedPrecondition(
      executor.Report(id, token, Report(id, 1, {0}))));
  EXPECT_FALSE(executor.Cancel(id, "again"));
  executor.PollNow();  // the job has ended: its files go
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(data_dir_) /
                                       "cases" / FormatCaseId(id)));
}

TEST_F(SlurmExecutorTest, AWorkerTokenAuthorizesItsOwnCaseOnly) {
  SlurmExecutor& executor = Start();
  const int64_t a = Queue("h1");
  const int64_t b = Queue("h2");
  WaitForSubmissions(2);
  v1::StartRunRequest start;
  start.set_job_id("101");
  start.set_host("node7");
  EXPECT_TRUE(
      absl::IsUnauthenticated(executor.StartRun(a, "", start).status()));
  EXPECT_TRUE(absl::IsUnauthenticated(
      executor.StartRun(a, std::string(64, '0'), start).status()));
  auto other = executor.StartRun(b, Token(a), start);
  EXPECT_TRUE(absl::IsPermissionDenied(other.status()));
  EXPECT_THAT(other.status().message(), HasSubstr("is for case c-000001"));
  EXPECT_TRUE(absl::IsPermissionDenied(
      executor.Report(b, Token(a), Report(b, 1, {0, 1}))));
  EXPECT_EQ(history_->Extent(b)->first, 0);

  auto run = executor.StartRun(a, Token(a), start);
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_EQ(run->spec().name(), test::DemoSpec().name());
  EXPECT_EQ(run->spec_hash(), "h1");
  EXPECT_FALSE(run->resume());
  EXPECT_THAT(Messages(a).back(),
              HasSubstr("running on node7 as Slurm job 101"));
}

TEST_F(SlurmExecutorTest, AReportSentAgainIsStoredOnce) {
  SlurmExecutor& executor = Start();
  const int64_t id = Queue();
  WaitForSubmissions(1);
  const std::string token = Token(id);
  ASSERT_TRUE(executor.StartRun(id, token, {}).ok());
  ASSERT_TRUE(executor.Report(id, token, Report(id, 1, {0, 1, 2})).ok());
  // Its answer lost, the worker sends batch 1 again, then batch 2.
  ASSERT_TRUE(executor.Report(id, token, Report(id, 1, {0, 1, 2})).ok());
  ASSERT_TRUE(executor.Report(id, token, Report(id, 2, {3, 4})).ok());
  auto extent = history_->Extent(id);
  ASSERT_TRUE(extent.ok());
  EXPECT_EQ(extent->first, 5);
  EXPECT_EQ(extent->second, 4);
  // A worker may not change the state.
  v1::ReportRequest state = Report(id, 3, {});
  state.add_events()->set_state(v1::SUCCEEDED);
  EXPECT_TRUE(absl::IsInvalidArgument(executor.Report(id, token, state)));

  v1::FinishRunRequest finish;
  finish.mutable_derivatives()->add_derivatives()->set_name("Cm_alpha");
  ASSERT_TRUE(executor.FinishRun(id, token, finish).ok());
  EXPECT_EQ(Get(id).state(), v1::SUCCEEDED);
  EXPECT_TRUE(
      absl::IsFailedPrecondition(executor.FinishRun(id, token, finish)));
}

TEST_F(SlurmExecutorTest, ARestartedDaemonFollowsItsJobs) {
  Start();
  const int64_t id = Queue();
  WaitForSubmissions(1);
  const std::string token = Token(id);
  ASSERT_TRUE(executor_->StartRun(id, token, {}).ok());
  ASSERT_TRUE(executor_->Report(id, token, Report(id, 1, {0, 1})).ok());
  executor_.reset();  // the daemon stops; the job runs on

  queue_ = std::make_unique<CaseQueue>(16);
  executor_ = std::make_unique<SlurmExecutor>(
      *queue_, *cases_, *history_, *jobs_, hub_, prepared_, slurm_, options_);
  EXPECT_TRUE(executor_->Adopt(id));
  EXPECT_FALSE(executor_->Adopt(id + 1));
  executor_->Start();
  // The worker's resent batch 1 is not stored twice; batch 2 is.
  ASSERT_TRUE(executor_->Report(id, token, Report(id, 1, {0, 1})).ok());
  ASSERT_TRUE(executor_->Report(id, token, Report(id, 2, {2})).ok());
  EXPECT_EQ(history_->Extent(id)->first, 3);
  EXPECT_EQ(slurm_.submitted().size(), 1u);
  EXPECT_THAT(Messages(id).back(), HasSubstr("following Slurm job 101 again"));
}

TEST_F(SlurmExecutorTest, AJobTheClusterRefusesFailsTheCase) {
  slurm_.refuse();
  Start();
  const int64_t id = Queue();
  for (int i = 0; i < 500 && Get(id).state() != v1::FAILED; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(Get(id).state(), v1::FAILED);
  EXPECT_THAT(Get(id).error(), HasSubstr("invalid partition"));
}

}  // namespace
}  // namespace dynderiv::server
