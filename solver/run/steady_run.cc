#include "solver/run/steady_run.h"

#include <cmath>

#include "solver/flow/residual.h"
#include "solver/time/lu_sgs.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::run {
namespace {

void FillOutputFields(const flow::FlowBlock& block,
                      const flow::ResidualEvaluator& residual,
                      SteadyResult* result) {
  const std::vector<double>& w = residual.primitive();
  const double gamma = residual.gas().gamma;
  const double p_inf = residual.freestream()[4];
  for (int k = 0; k < block.ck(); ++k) {
    for (int j = 0; j < block.cj(); ++j) {
      for (int i = 0; i < block.ci(); ++i) {
        const double* p = w.data() + flow::kVars * block.Cell(i, j, k);
        result->density.push_back(p[0]);
        result->velocity.insert(result->velocity.end(), {p[1], p[2], p[3]});
        result->pressure.push_back(p[4]);
        const double speed = std::sqrt(p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
        result->mach.push_back(speed / std::sqrt(gamma * p[4] / p[0]));
        result->cp.push_back(2.0 * (p[4] - p_inf));
      }
    }
  }
  for (const auto& wall : residual.wall_faces()) {
    result->wall.push_back({block.Faces(wall.d).centre0[wall.face],
                            2.0 * (wall.pressure - p_inf)});
  }
}

}  // namespace

absl::StatusOr<SteadyResult> RunSteady(const FlowSetup& setup,
                                       const SteadyObserver& observer) {
  return RunSteady(setup, flow::RigidPose(), observer);
}

absl::StatusOr<SteadyResult> RunSteady(const FlowSetup& setup,
                                       const flow::RigidPose& pose,
                                       const SteadyObserver& observer) {
#ifdef _OPENMP
  if (setup.threads > 0) omp_set_num_threads(setup.threads);
#endif
  const grid::StructuredGrid& g = setup.grid.grid;
  flow::FlowBlock block(g.blocks[0], g.patches, setup.moment_centre);
  block.SetPose(pose);
  const flow::Primitive inf = flow::FreestreamState(setup.mach, setup.gas.gamma,
                                                    setup.alpha, setup.beta);
  flow::ResidualEvaluator residual(block, setup.gas, setup.scheme, inf);
  time::LuSgsSolver lusgs(residual);
  std::vector<double> u(size_t(flow::kVars * block.StoredCells()));
  const flow::Conservative q = setup.gas.ToConservative(inf);
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    for (int m = 0; m < flow::kVars; ++m) u[flow::kVars * c + m] = q[m];
  }
  SteadyResult result;
  auto report = time::IterateToConvergence(
      lusgs, u, setup.steady, nullptr, [&](int it, double res) {
        result.residual_history.push_back(res);
        if (!observer) return true;
        // The wall pressures are those of the state the residual was taken
        // of: the coefficients lag the update by one iteration.
        return observer(it, res,
                        loads::IntegrateLoads(residual, setup.reference,
                                              setup.alpha, setup.beta));
      });
  if (!report.ok()) return report.status();
  result.convergence = *report;
  // The loads and fields of the final state.
  std::vector<double> r(u.size());
  residual.Evaluate(u, r);
  result.coefficients =
      loads::IntegrateLoads(residual, setup.reference, setup.alpha, setup.beta);
  FillOutputFields(block, residual, &result);
  return result;
}

}  // namespace dynderiv::run
