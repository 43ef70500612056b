// Interfaces are invisible: one block split into 2 to 8 blocks, in every
// right-handed index orientation, gives the single block's residual to
// round-off, on a fixed and on a moving grid, and keeps a uniform flow
// uniform (the geometric conservation law across interfaces).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>

#include "solver/flow/flow_block.h"
#include "solver/flow/interface_exchange.h"
#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"
#include "solver/flow/spalart_allmaras.h"
#include "solver/flow/wall_distance.h"
#include "solver/grid/block_interface.h"
#include "solver/grid/block_split.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

const Eigen::Vector3d kPivot(0.3, -0.2, 0.25);

// A smooth supersonic flow with all five variables varying.
Conservative StateAt(const IdealGas& gas, const Eigen::Vector3d& x) {
  const Primitive w{1.0 + 0.2 * std::sin(2.0 * x.x() + x.z()),
                    2.0 + 0.3 * std::cos(1.5 * x.y()),
                    0.2 * std::sin(3.0 * x.z()),
                    0.1 + 0.2 * std::cos(2.0 * x.x() * x.y()),
                    1.0 / gas.gamma + 0.1 * std::sin(x.x() + 2.0 * x.y())};
  return gas.ToConservative(w);
}

RigidPose Pitching() {
  RigidPose pose;
  pose.rotation = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  pose.pivot = kPivot + Eigen::Vector3d(0.0, 0.0, 0.05);
  pose.velocity = Eigen::Vector3d(0.0, 0.02, 0.1);
  pose.angular_velocity = Eigen::Vector3d(0.01, 0.2, -0.05);
  return pose;
}

// One grid's blocks, evaluators and states, the states set from `state`
// at the cell centres and the interfaces exchanged.
struct BlockSystem {
  std::vector<std::unique_ptr<FlowBlock>> blocks;
  std::vector<std::unique_ptr<ResidualEvaluator>> residuals;
  std::vector<std::vector<double>> u, r;

  BlockSystem(const grid::StructuredGrid& g, const SchemeOptions& scheme,
              const RigidPose& pose, bool uniform) {
    const IdealGas gas;
    const Primitive freestream = FreestreamState(2.0, gas.gamma, 0.1, 0.05);
    std::vector<const FlowBlock*> views;
    for (int b = 0; b < int(g.blocks.size()); ++b) {
      blocks.push_back(std::make_unique<FlowBlock>(
          g.blocks[b], grid::BlockPatches(g, b), kPivot));
      blocks.back()->SetPose(pose);
      views.push_back(blocks.back().get());
      residuals.push_back(std::make_unique<ResidualEvaluator>(
          *blocks.back(), gas, scheme, freestream));
      const FlowBlock& fb = *blocks.back();
      u.push_back(
          residuals.back()->UniformState(gas.ToConservative(freestream)));
      r.emplace_back(u.back().size(), 0.0);
      if (uniform) continue;
      for (int k = 0; k < fb.ck(); ++k) {
        for (int j = 0; j < fb.cj(); ++j) {
          for (int i = 0; i < fb.ci(); ++i) {
            const Conservative q = StateAt(gas, fb.CentreReference(i, j, k));
            std::copy(q.begin(), q.end(),
                      u.back().begin() + kVars * fb.Cell(i, j, k));
          }
        }
      }
    }
    InterfaceExchange exchange(g, views);
    std::vector<std::vector<double>*> states;
    for (auto& s : u) states.push_back(&s);
    exchange.Exchange(states);
    for (size_t b = 0; b < blocks.size(); ++b)
      residuals[b]->Evaluate(u[b], r[b]);
  }
};

// The largest difference between the split grid's residual and the single
// block's, cell by cell (cells matched by their centres), relative to the
// largest residual.
double ResidualMismatch(const grid::StructuredGrid& single,
                        const grid::StructuredGrid& split,
                        const SchemeOptions& scheme, const RigidPose& pose) {
  const BlockSystem one(single, scheme, pose, false);
  const BlockSystem many(split, scheme, pose, false);
  const FlowBlock& whole = *one.blocks[0];
  double scale = 0.0, worst = 0.0;
  int64_t matched = 0;
  for (size_t b = 0; b < many.blocks.size(); ++b) {
    const FlowBlock& fb = *many.blocks[b];
    for (int k = 0; k < fb.ck(); ++k) {
      for (int j = 0; j < fb.cj(); ++j) {
        for (int i = 0; i < fb.ci(); ++i) {
          const Eigen::Vector3d x = fb.CentreReference(i, j, k);
          int64_t best = -1;
          double nearest = 1e9;
          for (int kk = 0; kk < whole.ck(); ++kk) {
            for (int jj = 0; jj < whole.cj(); ++jj) {
              for (int ii = 0; ii < whole.ci(); ++ii) {
                const double dist =
                    (whole.CentreReference(ii, jj, kk) - x).norm();
                if (dist < nearest) {
                  nearest = dist;
                  best = whole.Cell(ii, jj, kk);
                }
              }
            }
          }
          EXPECT_LT(nearest, 1e-12);
          ++matched;
          const int64_t c = fb.Cell(i, j, k);
          for (int m = 0; m < kVars; ++m) {
            const double a = many.r[b][kVars * c + m];
            const double e = one.r[0][kVars * best + m];
            worst = std::max(worst, std::abs(a - e));
            scale = std::max(scale, std::abs(e));
          }
        }
      }
    }
  }
  EXPECT_EQ(matched, whole.CellCount());
  return worst / scale;
}

grid::StructuredGrid Single() {
  grid::StructuredGrid g;
  g.blocks.push_back(testing::DistortedBox(10, 8, 6));
  g.patches = testing::OpenBoxPatches();
  return g;
}

// Cut in i, then across the periodic seam in j, then in k: 2, 4, 8 blocks,
// the later blocks reoriented.
grid::StructuredGrid Split(int blocks, const std::array<int, 3>& t,
                           const grid::StructuredGrid& single = Single()) {
  grid::StructuredGrid g = *grid::SplitBlock(single, 0, 0, 4);
  if (blocks >= 4) {
    g = *grid::SplitBlock(g, 0, 1, 3);
    g = *grid::SplitBlock(g, 1, 1, 5);
  }
  if (blocks >= 8) {
    for (int b = 0; b < 4; ++b) g = *grid::SplitBlock(g, b, 2, 2 + b % 2);
  }
  for (int b = 1; b < int(g.blocks.size()); ++b) {
    const std::array<int, 3> rotated{t[b % 3], t[(b + 1) % 3], t[(b + 2) % 3]};
    g = *grid::ReindexBlock(g, b, b % 2 ? t : rotated);
  }
  for (size_t n = 0; n < g.interfaces.size(); ++n) {
    EXPECT_TRUE(grid::CheckInterface(g, "interface", g.interfaces[n]).ok());
  }
  return g;
}

TEST(MultiBlockResidualTest, SplitGridsGiveTheSingleBlockResidual) {
  SchemeOptions nnd;
  SchemeOptions roe;
  roe.flux = SchemeOptions::Flux::kRoe;
  roe.limiter = SchemeOptions::Limiter::kVanAlbada;
  roe.entropy_fix = 0.1;
  const grid::StructuredGrid single = Single();
  for (const auto& t : grid::RightHandedTransforms()) {
    for (int blocks : {2, 4, 8}) {
      const grid::StructuredGrid split = Split(blocks, t);
      ASSERT_EQ(int(split.blocks.size()), blocks);
      for (const SchemeOptions& scheme : {nnd, roe}) {
        EXPECT_LT(ResidualMismatch(single, split, scheme, RigidPose()), 1e-12)
            << blocks << " blocks, transform " << t[0] << " " << t[1] << " "
            << t[2];
      }
    }
  }
}

TEST(MultiBlockResidualTest, SplitGridsGiveTheSingleBlockResidualWhileMoving) {
  SchemeOptions roe;
  roe.flux = SchemeOptions::Flux::kRoe;
  const grid::StructuredGrid single = Single();
  for (const auto& t : grid::RightHandedTransforms()) {
    EXPECT_LT(ResidualMismatch(single, Split(8, t), roe, Pitching()), 1e-12);
  }
}

TEST(MultiBlockResidualTest, AUniformFlowStaysUniformOnAMovingSplitGrid) {
  for (const auto& t : grid::RightHandedTransforms()) {
    const BlockSystem system(Split(8, t), SchemeOptions(), Pitching(), true);
    double worst = 0.0;
    for (size_t b = 0; b < system.blocks.size(); ++b) {
      const FlowBlock& fb = *system.blocks[b];
      for (int k = 0; k < fb.ck(); ++k) {
        for (int j = 0; j < fb.cj(); ++j) {
          for (int i = 0; i < fb.ci(); ++i) {
            for (int m = 0; m < kVars; ++m) {
              worst = std::max(
                  worst, std::abs(system.r[b][kVars * fb.Cell(i, j, k) + m]) /
                             fb.Volume(i, j, k));
            }
          }
        }
      }
    }
    EXPECT_LT(worst, 1e-12);
  }
}

// The patched box: a periodic seam in j, which the 8-block split turns
// into an interface, a no-slip wall along part of k_min, in- and outflow
// in i, far field at k_max.
grid::StructuredGrid ViscousBox() { return testing::PatchedBox(10, 8, 6); }

// Mean-flow and (with SA) ν̃ residuals of a viscous multi-block flow, per
// block, interior order for ν̃, with a smooth state and ν̃ field.
struct ViscousResiduals {
  std::unique_ptr<MultiBlockFlow> flow;
  std::vector<double> r;
  std::vector<std::vector<double>> nu_r;
};

// `shocked`: Roe with the carbuncle fix, and beyond an oblique plane that
// crosses the splits' interfaces and the seam the state's pressure
// tripled, density doubled and velocity halved (a compression).
ViscousResiduals EvaluateViscous(const grid::StructuredGrid& g, bool turbulent,
                                 const RigidPose& pose, bool shocked = false) {
  const IdealGas gas;
  const Primitive freestream = FreestreamState(2.0, gas.gamma, 0.1, 0.05);
  SchemeOptions roe;
  roe.flux = SchemeOptions::Flux::kRoe;
  roe.limiter = SchemeOptions::Limiter::kVanAlbada;
  roe.carbuncle_fix = shocked;
  ViscousResiduals out;
  out.flow = std::make_unique<MultiBlockFlow>(g, kPivot, gas, roe, freestream);
  MultiBlockFlow& flow = *out.flow;
  ViscousModel model;
  model.reynolds = 500.0;
  model.theta_inf = 1.0 / gas.gamma;
  model.wall_temperature_ratio = 1.2;
  std::vector<const FlowBlock*> blocks;
  for (int b = 0; b < flow.size(); ++b) blocks.push_back(&flow.block(b));
  for (int b = 0; b < flow.size(); ++b) {
    flow.residual(b).SetViscous(model);
    if (turbulent) {
      flow.residual(b).SetTurbulence(WallDistance(g, blocks, b));
    }
  }
  flow.SetPose(pose);
  std::vector<double> u = flow.UniformState(gas.ToConservative(freestream));
  for (int b = 0; b < flow.size(); ++b) {
    const FlowBlock& fb = flow.block(b);
    double* part = u.data() + flow.Offset(b);
    for (int k = 0; k < fb.ck(); ++k) {
      for (int j = 0; j < fb.cj(); ++j) {
        for (int i = 0; i < fb.ci(); ++i) {
          const Eigen::Vector3d x = fb.CentreReference(i, j, k);
          Conservative q = StateAt(gas, x);
          if (shocked && x.x() + 0.6 * x.y() + 0.4 * x.z() > 0.85) {
            Primitive w = gas.ToPrimitive(q.data());
            w[0] *= 2.0;
            for (int m = 1; m < 4; ++m) w[m] *= 0.5;
            w[4] *= 3.0;
            q = gas.ToConservative(w);
          }
          const int64_t c = fb.Cell(i, j, k);
          std::copy(q.begin(), q.end(), part + kVars * c);
          if (turbulent) {
            part[kVars * fb.StoredCells() + c] =
                3.0 + 2.0 * std::sin(x.x() + 1.3 * x.y() - 0.7 * x.z());
          }
        }
      }
    }
  }
  flow.Evaluate(u, out.r);
  if (!turbulent) return out;
  for (int b = 0; b < flow.size(); ++b) {
    ResidualEvaluator& residual = flow.residual(b);
    out.nu_r.emplace_back(size_t(flow.block(b).CellCount()), 0.0);
    residual.turbulence()->Evaluate(
        residual.primitive(),
        u.data() + flow.Offset(b) + kVars * flow.block(b).StoredCells(),
        out.nu_r.back());
  }
  return out;
}

// The largest mismatch, relative to the largest value, of the split grid's
// mean-flow (and ν̃) residuals against the single block's.
std::pair<double, double> ViscousMismatch(const grid::StructuredGrid& single,
                                          const grid::StructuredGrid& split,
                                          bool turbulent, const RigidPose& pose,
                                          bool shocked = false) {
  const ViscousResiduals one =
      EvaluateViscous(single, turbulent, pose, shocked);
  const ViscousResiduals many =
      EvaluateViscous(split, turbulent, pose, shocked);
  const FlowBlock& whole = one.flow->block(0);
  double worst = 0.0, scale = 0.0, nu_worst = 0.0, nu_scale = 0.0;
  for (int b = 0; b < many.flow->size(); ++b) {
    const FlowBlock& fb = many.flow->block(b);
    for (int k = 0; k < fb.ck(); ++k) {
      for (int j = 0; j < fb.cj(); ++j) {
        for (int i = 0; i < fb.ci(); ++i) {
          const Eigen::Vector3d x = fb.CentreReference(i, j, k);
          int best[3] = {-1, -1, -1};
          double nearest = 1e9;
          for (int kk = 0; kk < whole.ck(); ++kk) {
            for (int jj = 0; jj < whole.cj(); ++jj) {
              for (int ii = 0; ii < whole.ci(); ++ii) {
                const double d = (whole.CentreReference(ii, jj, kk) - x).norm();
                if (d < nearest) {
                  nearest = d;
                  best[0] = ii;
                  best[1] = jj;
                  best[2] = kk;
                }
              }
            }
          }
          EXPECT_LT(nearest, 1e-12);
          const int64_t c = fb.Cell(i, j, k);
          const int64_t e = whole.Cell(best[0], best[1], best[2]);
          for (int m = 0; m < kVars; ++m) {
            const double a = many.r[many.flow->Offset(b) + kVars * c + m];
            const double ref = one.r[kVars * e + m];
            worst = std::max(worst, std::abs(a - ref));
            scale = std::max(scale, std::abs(ref));
          }
          if (!turbulent) continue;
          const double a =
              many.nu_r[b][i + int64_t{fb.ci()} * (j + int64_t{fb.cj()} * k)];
          const double ref =
              one.nu_r[0]
                      [best[0] + int64_t{whole.ci()} *
                                     (best[1] + int64_t{whole.cj()} * best[2])];
          nu_worst = std::max(nu_worst, std::abs(a - ref));
          nu_scale = std::max(nu_scale, std::abs(ref));
        }
      }
    }
  }
  return {worst / scale, turbulent ? nu_worst / nu_scale : 0.0};
}

// The viscous fluxes across an interface are those inside a block: the
// donors' gradients and centres, the wall distance to every block's walls.
// So are those across a periodic seam, which the single block and the
// 2-block split hold as a pair of patches and the 8-block split as an
// interface. With the seam's ghosts taking the inside cell's gradient and
// the face normal for the line, the 8-block residuals differed by 1–4e-4
// (laminar and SA mean flow) and 0.9 % (ν̃): the seam's two face copies
// carried different fluxes.
TEST(MultiBlockResidualTest, ViscousSplitGridsGiveTheSingleBlockResiduals) {
  const grid::StructuredGrid single = ViscousBox();
  for (const auto& t : grid::RightHandedTransforms()) {
    for (int blocks : {2, 8}) {
      const grid::StructuredGrid split = Split(blocks, t, single);
      for (bool turbulent : {false, true}) {
        for (const RigidPose& pose : {RigidPose(), Pitching()}) {
          const auto [flow, nu] =
              ViscousMismatch(single, split, turbulent, pose);
          EXPECT_LT(flow, 1e-12)
              << blocks << " blocks, " << (turbulent ? "SA" : "laminar")
              << ", transform " << t[0] << " " << t[1] << " " << t[2];
          EXPECT_LT(nu, 1e-12) << blocks << " blocks, transform " << t[0] << " "
                               << t[1] << " " << t[2];
        }
      }
    }
  }
}

// The carbuncle fix keeps interfaces invisible: each block's shock-sensor
// weights reach its neighbours' interface ghosts (MultiBlockFlow::
// ExchangeCellFields), so both sides blend an interface's faces alike.
TEST(MultiBlockResidualTest, CarbuncleFixKeepsSplitGridsTheSingleBlock) {
  const grid::StructuredGrid single = ViscousBox();
  // The sensor finds the jump, and only the jump: Rusanov's flux in full
  // beside it, Roe's in most of the box.
  const ViscousResiduals shocked =
      EvaluateViscous(single, false, RigidPose(), true);
  const FlowBlock& box = shocked.flow->block(0);
  const std::vector<double>& weight = shocked.flow->residual(0).shock_fields();
  int full = 0, none = 0;
  for (int k = 0; k < box.ck(); ++k) {
    for (int j = 0; j < box.cj(); ++j) {
      for (int i = 0; i < box.ci(); ++i) {
        const double w = weight[ShockSensor::kFields * box.Cell(i, j, k)];
        full += w == 1.0;
        none += w == 0.0;
      }
    }
  }
  EXPECT_GT(full, 0);
  EXPECT_GT(none, box.CellCount() / 2);
  for (const auto& t : grid::RightHandedTransforms()) {
    for (int blocks : {2, 8}) {
      const grid::StructuredGrid split = Split(blocks, t, single);
      const auto [flow, nu] =
          ViscousMismatch(single, split, false, Pitching(), true);
      EXPECT_LT(flow, 1e-12) << blocks << " blocks, transform " << t[0] << " "
                             << t[1] << " " << t[2];
    }
  }
}

}  // namespace
}  // namespace dynderiv::flow
