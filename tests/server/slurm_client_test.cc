// What the executor reads of Slurm's commands and writes on sbatch's
// command line, against output captured from Slurm 22.05.
#include "server/slurm_client.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "server/command_runner.h"
#include "server/job_time_limit.h"

namespace dynderiv::server {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;

TEST(SlurmClientTest, SbatchTakesTheJobsSettingsAndTheScriptLast) {
  SlurmJobRequest job;
  job.name = "dynderiv-c-000003-demo";
  job.script_path = "/data/cases/c-000003/job.sh";
  job.output_path = "/data/cases/c-000003/slurm-%j.out";
  job.work_dir = "/data/cases/c-000003";
  job.cpus = 4;
  job.time_limit_minutes = 90;
  job.partition = "batch";
  job.qos = "normal";
  job.extra_args = {"--exclusive"};
  const std::vector<std::string> args = SbatchArguments(job);
  EXPECT_THAT(args, Contains("--job-name=dynderiv-c-000003-demo"));
  EXPECT_THAT(args, Contains("--cpus-per-task=4"));
  EXPECT_THAT(args, Contains("--time=90"));
  EXPECT_THAT(args, Contains("--partition=batch"));
  EXPECT_THAT(args, Contains("--qos=normal"));
  EXPECT_THAT(args, Contains("--no-requeue"));
  EXPECT_THAT(args, Contains("--parsable"));
  for (const std::string& a : args) EXPECT_NE(a.rfind("--account", 0), 0u);
  EXPECT_EQ(args[args.size() - 2], "--exclusive");
  EXPECT_EQ(args.back(), job.script_path);
}

TEST(SlurmClientTest, ParsesTheJobIdSbatchPrints) {
  EXPECT_EQ(*ParseSbatchJobId("4242\n"), "4242");
  EXPECT_EQ(*ParseSbatchJobId("4242;cluster2\n"), "4242");
  EXPECT_TRUE(absl::IsInvalidArgument(
      ParseSbatchJobId("sbatch: error: Batch job submission failed").status()));
  EXPECT_TRUE(absl::IsInvalidArgument(ParseSbatchJobId("").status()));
}

TEST(SlurmClientTest, ParsesSqueueAndSacctStates) {
  // squeue --format=%i|%T|%r; sacct --parsable2 -o JobID,State,Reason.
  const auto jobs = ParseJobStates(
      "101|RUNNING|None\n102|PENDING|Resources\n103|TIMEOUT|TimeLimit\n"
      "104|CANCELLED by 0|None\n104.batch|CANCELLED|None\n\n");
  ASSERT_EQ(jobs.size(), 4u);
  EXPECT_EQ(jobs.at("101").state, "RUNNING");
  EXPECT_EQ(jobs.at("101").reason, "");
  EXPECT_EQ(jobs.at("102").reason, "Resources");
  EXPECT_EQ(jobs.at("103").state, "TIMEOUT");
  EXPECT_EQ(jobs.at("104").state, "CANCELLED");
  EXPECT_TRUE(IsEndedSlurmState("TIMEOUT"));
  EXPECT_TRUE(IsEndedSlurmState("NODE_FAIL"));
  EXPECT_FALSE(IsEndedSlurmState("COMPLETING"));
  EXPECT_FALSE(IsEndedSlurmState("PENDING"));
}

TEST(CommandRunnerTest, CapturesOutputAndExitCodeAndStopsAHang) {
  auto ok = RunCommand({"sh", "-c", "echo out; echo err >&2; exit 3"},
                       std::chrono::seconds(10));
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(ok->exit_code, 3);
  EXPECT_EQ(ok->out, "out\n");
  EXPECT_EQ(ok->err, "err\n");
  EXPECT_TRUE(absl::IsNotFound(
      RunCommand({"/nonexistent/sbatch"}, std::chrono::seconds(1)).status()));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(absl::IsDeadlineExceeded(
      RunCommand({"sleep", "30"}, std::chrono::milliseconds(200)).status()));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(JobTimeLimitTest, FollowsTheCostWithinTheSitesBounds) {
  TimeLimitPolicy p;
  p.seconds_per_cell_iteration = 1e-5;
  p.safety_factor = 2;
  p.min_minutes = 10;
  p.max_minutes = 600;
  // 1e8 cell-iterations: 1000 s, 2000 s with the factor: 34 minutes.
  EXPECT_EQ(JobTimeLimitMinutes(1e8, 1, p), 34);
  // 500 s on 4 CPUs: 9 minutes, raised to the minimum.
  EXPECT_EQ(JobTimeLimitMinutes(1e8, 4, p), 10);
  EXPECT_EQ(JobTimeLimitMinutes(1e3, 1, p), 10);
  EXPECT_EQ(JobTimeLimitMinutes(1e12, 1, p), 600);
}

}  // namespace
}  // namespace dynderiv::server
