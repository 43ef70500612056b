#ifndef DYNDERIV_TESTS_SOLVER_TIME_TIME_TEST_PROBLEM_H_
#define DYNDERIV_TESTS_SOLVER_TIME_TIME_TEST_PROBLEM_H_

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/time/pseudo_time_solver.h"
#include "tests/solver/flow/flow_test_grids.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::time::testing {

using flow::kVars;
using grid::BlockFace;
using grid::BoundaryKind;
using grid::BoundaryPatch;

// A small distorted, moving box with every boundary kind but the axis and a
// state perturbed by 1e-3 around a uniform one: the pseudo-time solvers'
// test problem (Roe, van Albada unless said; without a limiter the residual
// is a smooth function of the state, as Newton's method wants).
struct Problem {
  explicit Problem(const std::vector<BoundaryPatch>& patches,
                   flow::SchemeOptions::Limiter limiter =
                       flow::SchemeOptions::Limiter::kVanAlbada)
      : block(flow::testing::DistortedBox(6, 5, 4), patches,
              Eigen::Vector3d(0.6, 0.5, 0.4)),
        residual(block, gas, Scheme(limiter),
                 flow::FreestreamState(0.7, 1.4, 0.1, 0.05)) {
    flow::RigidPose pose;
    pose.velocity = Eigen::Vector3d(0.1, -0.2, 0.3);
    pose.angular_velocity = Eigen::Vector3d(0.2, 0.4, -0.1);
    block.SetPose(pose);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    u.resize(size_t(kVars * block.StoredCells()));
    const flow::Primitive state{1.1, 0.5, -0.2, 0.3, 0.8};
    for (int64_t c = 0; c < block.StoredCells(); ++c) {
      flow::Primitive w = state;
      for (int m = 0; m < kVars; ++m) w[m] *= 1.0 + 1e-3 * unit(random);
      const flow::Conservative q = gas.ToConservative(w);
      for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
    }
  }
  static flow::SchemeOptions Scheme(flow::SchemeOptions::Limiter limiter) {
    flow::SchemeOptions s;
    s.flux = flow::SchemeOptions::Flux::kRoe;
    s.limiter = limiter;
    s.entropy_fix = 0.1;
    return s;
  }
  // Row of interior cell (i, j, k), component m, in the dense system.
  int Row(int i, int j, int k, int m) const {
    return kVars * (i + block.ci() * (j + block.cj() * k)) + m;
  }

  flow::IdealGas gas{1.4};
  flow::FlowBlock block;
  flow::ResidualEvaluator residual;
  std::vector<double> u;
};

inline std::vector<BoundaryPatch> Patches(BlockFace wall) {
  std::vector<BoundaryPatch> p = {
      {0, BlockFace::kIMin, BoundaryKind::kSupersonicOutflow},
      {0, BlockFace::kIMax, BoundaryKind::kFarField},
      {0, BlockFace::kJMin, BoundaryKind::kPeriodic},
      {0, BlockFace::kJMax, BoundaryKind::kPeriodic},
      {0, BlockFace::kKMin, BoundaryKind::kSymmetry},
      {0, BlockFace::kKMax, BoundaryKind::kFarField}};
  for (BoundaryPatch& patch : p) {
    if (patch.face == wall) patch.kind = BoundaryKind::kWall;
  }
  return p;
}

// One backward-Euler step of Δt from the problem's state: R* keeps the
// solution near Uⁿ.
struct DualTimeStep {
  DualTimeStep(const Problem& a, double dt) : un(a.u) {
    terms.dt = dt;
    terms.a0 = 1.0;
    terms.a1 = -1.0;
    terms.a2 = 0.0;
    terms.u_n = &un;
  }
  std::vector<double> un;
  PhysicalTimeTerms terms;
};

#ifdef _OPENMP
// The state after three iterations, at `cfl`, of one dual-time step of
// Δt = 0.3 by the solver `make(residual)` returns, on 1, 2 and 3 threads.
template <class MakeSolver>
std::vector<std::vector<double>> StatesByThreadCount(const MakeSolver& make,
                                                     double cfl) {
  std::vector<std::vector<double>> states;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Problem a(Patches(BlockFace::kKMin));
    DualTimeStep step(a, 0.3);
    auto solver = make(a.residual);
    for (int it = 0; it < 3; ++it) {
      auto report = solver->Iterate(a.u, cfl, &step.terms);
      EXPECT_TRUE(report.ok()) << report.status();
    }
    states.push_back(a.u);
  }
  omp_set_num_threads(1);
  return states;
}
#endif

}  // namespace dynderiv::time::testing

#endif  // DYNDERIV_TESTS_SOLVER_TIME_TIME_TEST_PROBLEM_H_
