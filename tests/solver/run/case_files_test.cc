// Every case file shipped in cases/ is valid: it parses (unknown fields
// are errors), its run plan, estimates and grid build, and the grid has no
// bad cell — so a user's first run never fails on a bundled case.
#include <gtest/gtest.h>

#include <filesystem>

#include "solver/grid/block_metrics.h"
#include "solver/grid/grid_quality.h"
#include "solver/spec/case_file.h"
#include "solver/spec/flow_setup.h"
#include "solver/spec/resolved_case.h"
#include "solver/spec/run_plan.h"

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
    auto spec = spec::ReadCaseFile(entry.path().string());
    ASSERT_TRUE(spec.ok()) << spec.status();
    EXPECT_FALSE(spec->name().empty());
    spec::ResolveOptions options;
    options.files.case_dir = entry.path().parent_path().string();
    auto resolved = spec::ResolveCase(*spec, options);
    ASSERT_TRUE(resolved.ok()) << resolved.status();
    // A flat plate runs steady at zero incidence: no derivative to
    // estimate.
    EXPECT_EQ(resolved->estimates.empty(), spec->geometry().has_flat_plate());
    const grid::StructuredGrid& g = resolved->flow.grid.grid;
    // One block, but for a finned body's cuts.
    if (!spec->geometry().has_finned_body()) {
      ASSERT_EQ(g.blocks.size(), 1u);
    }
    std::vector<grid::BlockMetrics> metrics;
    for (const auto& block : g.blocks) {
      metrics.push_back(grid::ComputeMetrics(block));
    }
    const grid::GridQuality q = grid::AssessQuality(g, metrics);
    EXPECT_EQ(q.non_positive_volumes, 0);
  }
  EXPECT_GE(count, 30);
}

}  // namespace
}  // namespace dynderiv::run
