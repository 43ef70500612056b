#include "solver/time/pseudo_time.h"

#include <utility>
#include <vector>

#include "gtest/gtest.h"

namespace dynderiv::time {
namespace {

// Reports a scripted residual sequence, one value an iteration.
class ScriptedSolver : public PseudoTimeSolver {
 public:
  explicit ScriptedSolver(std::vector<double> residuals)
      : residuals_(std::move(residuals)) {}
  absl::StatusOr<IterationReport> Iterate(std::vector<double>&, double,
                                          const PhysicalTimeTerms*) override {
    IterationReport report;
    report.residual = residuals_.at(next_++);
    return report;
  }
  absl::StatusOr<double> ResidualNorm(std::vector<double>&,
                                      const PhysicalTimeTerms*) override {
    return residuals_.at(next_);
  }
  const std::vector<double>& residual() const override { return none_; }

 private:
  std::vector<double> residuals_;
  std::vector<double> none_;
  size_t next_ = 0;
};

PseudoTimeControls Controls() {
  PseudoTimeControls c;
  c.cfl = 10.0;
  c.max_iterations = 8;
  c.residual_drop = 3.0;
  return c;
}

// An aligned flat plate: the density residual of the freestream start is
// round-off, then grows as the boundary layer displaces the flow.
const std::vector<double> kGrowingThenFalling = {3e-15, 1e-3, 1.0,    0.1,
                                                 1e-2,  2e-3, 1.5e-3, 5e-4};

TEST(PseudoTimeTest, SteadySolveMeasuresTheDropFromTheLargestResidual) {
  ScriptedSolver solver(kGrowingThenFalling);
  std::vector<double> u;
  auto report = IterateToConvergence(solver, u, Controls(), nullptr);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_TRUE(report->converged);
  EXPECT_EQ(report->iterations, 8);  // 5e-4 is the first 3 orders below 1
  EXPECT_DOUBLE_EQ(report->initial_residual, 1.0);
  EXPECT_DOUBLE_EQ(report->first_residual, 3e-15);
}

TEST(PseudoTimeTest, DualTimeStepMeasuresFromItsFirstResidual) {
  // A step's reference is R*(Uⁿ) (its first) or the cycle's floor, not a
  // peak: the same sequence never drops 3 orders below 3e-15.
  ScriptedSolver solver(kGrowingThenFalling);
  std::vector<double> u, u_n;
  PhysicalTimeTerms terms;
  terms.dt = 0.1;
  terms.u_n = &u_n;
  auto report = IterateToConvergence(solver, u, Controls(), &terms);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_FALSE(report->converged);
  EXPECT_DOUBLE_EQ(report->initial_residual, 3e-15);
}

}  // namespace
}  // namespace dynderiv::time
