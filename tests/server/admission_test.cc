// Admission off the RPC thread: the bounded validation pool, the cache of
// grids built at submission, and the scheduler's two-part Submit (a repeat
// answered at once, a new case's grid built once, on a validation thread,
// and handed to its worker).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <future>
#include <thread>

#include "server/case_scheduler.h"
#include "server/connection_pool.h"
#include "server/history_store.h"
#include "server/prepared_cases.h"
#include "server/validation_pool.h"
#include "server/worker_pool.h"
#include "tests/server/server_test_support.h"

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;

TEST(ValidationPoolTest, RefusesPastTheBoundAndRunsEverythingItAccepted) {
  ValidationPool pool(1, 2);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::promise<void> started;
  std::atomic<int> ran{0};
  ASSERT_TRUE(pool.TrySchedule([&] {
    started.set_value();
    released.wait();
    ++ran;
  }));
  started.get_future().wait();  // the thread is busy; two may wait
  EXPECT_TRUE(pool.TrySchedule([&] { ++ran; }));
  EXPECT_TRUE(pool.TrySchedule([&] { ++ran; }));
  EXPECT_FALSE(pool.TrySchedule([&] { ++ran; }));
  release.set_value();
  pool.Close();
  EXPECT_EQ(ran.load(), 3);
  EXPECT_FALSE(pool.TrySchedule([&] { ++ran; }));
  EXPECT_EQ(ran.load(), 3);
}

class PreparedCasesTest : public ::testing::Test {
 protected:
  std::shared_ptr<spec::ResolvedCase> Built() {
    auto resolved = spec::ResolveCase(test::DemoSpec(), {});
    EXPECT_TRUE(resolved.ok()) << resolved.status();
    return std::make_shared<spec::ResolvedCase>(*std::move(resolved));
  }
};

TEST_F(PreparedCasesTest, TakenOnceAndOnlyForTheSameCase) {
  PreparedCases prepared(4, 1'000'000);
  auto c = Built();
  const uint64_t fingerprint = c->fingerprint;
  prepared.Put(7, c);
  EXPECT_EQ(prepared.Take(8, fingerprint), nullptr);
  EXPECT_EQ(prepared.Take(7, fingerprint + 1), nullptr);  // another spec
  EXPECT_EQ(prepared.size(), 0u);
  prepared.Put(7, c);
  EXPECT_EQ(prepared.Take(7, fingerprint), c);
  EXPECT_EQ(prepared.Take(7, fingerprint), nullptr);
}

TEST_F(PreparedCasesTest, BoundedByEntriesAndByCells) {
  auto c = Built();
  const int64_t cells = c->flow.grid.grid.CellCount();
  PreparedCases by_entries(2, 100 * cells);
  for (int64_t id = 1; id <= 3; ++id) by_entries.Put(id, Built());
  EXPECT_EQ(by_entries.size(), 2u);
  EXPECT_EQ(by_entries.Take(1, c->fingerprint), nullptr);  // the oldest
  EXPECT_NE(by_entries.Take(3, c->fingerprint), nullptr);

  PreparedCases by_cells(10, 2 * cells);
  for (int64_t id = 1; id <= 3; ++id) by_cells.Put(id, Built());
  EXPECT_EQ(by_cells.size(), 2u);
  PreparedCases too_small(10, cells - 1);
  too_small.Put(1, Built());
  EXPECT_EQ(too_small.size(), 0u);
}

class SchedulerAdmissionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = test::FreshDatabasePath("dynderiv_admission_");
    auto pool = ConnectionPool::Open(path_.string());
    ASSERT_TRUE(pool.ok()) << pool.status();
    pool_ = *std::move(pool);
    cases_ = std::make_unique<CaseStore>(*pool_);
    history_ = std::make_unique<HistoryStore>(*pool_);
    WorkerOptions workers;
    workers.data_dir = std::filesystem::temp_directory_path().string();
    // Never started: the queued cases stay queued.
    workers_ = std::make_unique<WorkerPool>(queue_, *cases_, *history_, hub_,
                                            prepared_, workers);
  }

  std::unique_ptr<CaseScheduler> Scheduler(CaseLimits limits = {}) {
    SchedulerOptions options;
    options.limits = limits;
    return std::make_unique<CaseScheduler>(*cases_, queue_, *workers_, hub_,
                                           prepared_, options);
  }

  // The answer and whether it came on the caller's thread.
  struct Answer {
    absl::StatusOr<SubmitOutcome> outcome = absl::UnknownError("none");
    bool inline_answer = false;
  };
  Answer SubmitAndWait(CaseScheduler& scheduler, const SubmitRequest& r) {
    std::promise<Answer> promise;
    const std::thread::id caller = std::this_thread::get_id();
    scheduler.SubmitAsync(r, [&](absl::StatusOr<SubmitOutcome> outcome) {
      promise.set_value(
          {std::move(outcome), std::this_thread::get_id() == caller});
    });
    return promise.get_future().get();
  }

  std::filesystem::path path_;
  std::unique_ptr<ConnectionPool> pool_;
  std::unique_ptr<CaseStore> cases_;
  std::unique_ptr<HistoryStore> history_;
  CaseQueue queue_{16};
  EventHub hub_;
  PreparedCases prepared_{8, 10'000'000};
  std::unique_ptr<WorkerPool> workers_;
};

TEST_F(SchedulerAdmissionTest, ANewCaseIsBuiltOffTheCallerAndARepeatIsNot) {
  auto scheduler = Scheduler();
  SubmitRequest r;
  r.spec = test::DemoSpec();
  r.request_id = "admission-1";
  r.owner = "test";
  const Answer first = SubmitAndWait(*scheduler, r);
  ASSERT_TRUE(first.outcome.ok()) << first.outcome.status();
  EXPECT_FALSE(first.outcome->existing);
  EXPECT_FALSE(first.inline_answer) << "the grid was built on the RPC thread";
  EXPECT_EQ(queue_.size(), 1u);
  // The grid waits for the worker, for this case only.
  EXPECT_EQ(prepared_.size(), 1u);

  const Answer repeat = SubmitAndWait(*scheduler, r);
  ASSERT_TRUE(repeat.outcome.ok()) << repeat.outcome.status();
  EXPECT_TRUE(repeat.outcome->existing);
  EXPECT_EQ(repeat.outcome->c.id(), first.outcome->c.id());
  EXPECT_TRUE(repeat.inline_answer) << "a repeat waited for a grid";
  EXPECT_EQ(prepared_.size(), 1u);
  EXPECT_EQ(queue_.size(), 1u);
}

TEST_F(SchedulerAdmissionTest, AGridPastTheLimitIsRefusedAndNothingStored) {
  CaseLimits small;
  small.max_cells = 1000;
  auto scheduler = Scheduler(small);
  SubmitRequest r;
  r.spec = test::DemoSpec();
  r.owner = "test";
  const Answer a = SubmitAndWait(*scheduler, r);
  EXPECT_EQ(a.outcome.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(a.outcome.status().message()), HasSubstr("cells"));
  auto stored = cases_->IdsInState(v1::QUEUED);
  ASSERT_TRUE(stored.ok());
  EXPECT_TRUE(stored->empty());
  EXPECT_EQ(prepared_.size(), 0u);
}

TEST_F(SchedulerAdmissionTest, ABadSpecIsAnsweredOnTheCallersThread) {
  auto scheduler = Scheduler();
  SubmitRequest r;
  r.spec = test::DemoSpec();
  r.spec.mutable_flow()->set_mach(-2);
  const Answer a = SubmitAndWait(*scheduler, r);
  EXPECT_EQ(a.outcome.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(a.outcome.status().message()),
              HasSubstr("spec.flow.mach"));
  EXPECT_TRUE(a.inline_answer);
}

TEST_F(SchedulerAdmissionTest, DrainingRefusesAndAnswersWhatWasAccepted) {
  auto scheduler = Scheduler();
  scheduler->StartDrain();
  SubmitRequest r;
  r.spec = test::DemoSpec();
  const Answer a = SubmitAndWait(*scheduler, r);
  EXPECT_EQ(a.outcome.status().code(), absl::StatusCode::kUnavailable);
}

// Never more solver threads than cores: workers × threads per case.
TEST(SolverThreadsTest, CappedAtTheCoresPerWorker) {
  EXPECT_EQ(SolverThreadsPerCase(4, 1, 2), 2);
  EXPECT_EQ(SolverThreadsPerCase(1, 1, 2), 1);
  EXPECT_EQ(SolverThreadsPerCase(8, 2, 16), 8);
  EXPECT_EQ(SolverThreadsPerCase(8, 4, 16), 4);
  EXPECT_EQ(SolverThreadsPerCase(2, 3, 2), 1);  // more workers than cores
  EXPECT_GE(AvailableCores(), 1);
}

}  // namespace
}  // namespace dynderiv::server
