// Every case file shipped in cases/ is valid: it parses (unknown fields
// are errors), its run plan, estimates and grid build, and the grid has no
// bad cell — so a user's first run never fails on a bundled case.
#include <gtest/gtest.h>

#include <filesystem>

#include "solver/grid/block_metrics.h"
#include "solver/grid/grid_quality.h"
#include "solver/run/case_file.h"
#include "solver/run/flow_setup.h"
#include "solver/run/run_plan.h"
#include "solver/theory/case_estimates.h"

namespace dynderiv::run {
namespace {

namespace fs = std::filesystem;

TEST(CaseFilesTest, EveryBundledCaseIsValid) {
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(
           fs::path(DYNDERIV_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".json") continue;
    // cases/reference/ holds reference points for the web report, not cases.
    if (entry.path().parent_path().filename() == "reference") continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    auto spec = ReadCaseFile(entry.path().string());
    ASSERT_TRUE(spec.ok()) << spec.status();
    EXPECT_FALSE(spec->name().empty());
    auto plan = MakeRunPlan(*spec);
    ASSERT_TRUE(plan.ok()) << plan.status();
    auto estimates = theory::EstimatesForCase(*spec);
    ASSERT_TRUE(estimates.ok()) << estimates.status();
    EXPECT_FALSE(estimates->empty());
    auto setup = MakeFlowSetup(*spec, grid::GridLimits(),
                               entry.path().parent_path().string());
    ASSERT_TRUE(setup.ok()) << setup.status();
    const grid::StructuredGrid& g = setup->grid.grid;
    const grid::GridQuality q =
        grid::AssessQuality(g, {grid::ComputeMetrics(g.blocks[0])});
    EXPECT_EQ(q.non_positive_volumes, 0);
  }
  EXPECT_GE(count, 30);
}

}  // namespace
}  // namespace dynderiv::run
