// Verification rung 2: a uniform flow stays uniform on a moving grid. The
// grid is a distorted box; it pitches about a point off every axis while
// plunging and yawing, and the residual of the freestream must stay at
// round-off (the discrete geometric conservation law), for both schemes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/geometry/analytic_bodies.h"
#include "solver/grid/body_of_revolution_grid.h"
#include "solver/time/lu_sgs.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

RigidPose PoseAt(double t) {
  RigidPose pose;
  const double k = 0.7, theta = 0.2 * std::sin(k * t),
               dtheta = 0.2 * k * std::cos(k * t);
  const double psi = 0.1 * std::sin(0.3 * t), dpsi = 0.03 * std::cos(0.3 * t);
  pose.rotation = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  pose.pivot = Eigen::Vector3d(0.3, -0.2, 0.25 + 0.1 * std::sin(k * t));
  pose.velocity = Eigen::Vector3d(0.0, 0.0, 0.1 * k * std::cos(k * t));
  // ω of R = Rz(ψ)·Ry(θ): ψ̇ ẑ + θ̇ Rz(ψ) ŷ.
  pose.angular_velocity =
      dpsi * Eigen::Vector3d::UnitZ() +
      dtheta * (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                Eigen::Vector3d::UnitY());
  return pose;
}

TEST(FreestreamPreservationTest, GeometricConservationLawHoldsPerCell) {
  FlowBlock block(testing::DistortedBox(10, 8, 6), testing::OpenBoxPatches(),
                  Eigen::Vector3d(0.3, -0.2, 0.25));
  block.SetPose(PoseAt(1.3));
  double worst = 0.0;
  for (int k = 0; k < block.ck(); ++k) {
    for (int j = 0; j < block.cj(); ++j) {
      for (int i = 0; i < block.ci(); ++i) {
        double swept = 0.0;
        const int ijk[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          const FaceSet& f = block.Faces(d);
          int hi[3] = {i, j, k};
          hi[d] = ijk[d] + 1;
          const int64_t a = f.Index(i, j, k), b = f.Index(hi[0], hi[1], hi[2]);
          swept += f.grid_speed[b] * f.area[b] - f.grid_speed[a] * f.area[a];
        }
        worst = std::max(worst, std::abs(swept) / block.Volume(i, j, k));
      }
    }
  }
  EXPECT_LT(worst, 1e-13);
  // Not vacuous: the faces do move.
  double fastest = 0.0;
  for (int d = 0; d < 3; ++d) {
    for (double v : block.Faces(d).grid_speed) {
      fastest = std::max(fastest, std::abs(v));
    }
  }
  EXPECT_GT(fastest, 0.05);
}

class FreestreamSchemeTest
    : public ::testing::TestWithParam<SchemeOptions::Flux> {};

TEST_P(FreestreamSchemeTest, UniformFlowStaysUniformFor100Steps) {
  FlowBlock block(testing::DistortedBox(10, 8, 6), testing::OpenBoxPatches(),
                  Eigen::Vector3d(0.3, -0.2, 0.25));
  const IdealGas gas{1.4};
  SchemeOptions scheme;
  scheme.entropy_fix = 0.1;  // Harten's δ for Roe (the case default)
  scheme.flux = GetParam();
  scheme.limiter = GetParam() == SchemeOptions::Flux::kRoe
                       ? SchemeOptions::Limiter::kVanAlbada
                       : SchemeOptions::Limiter::kMinmod;
  const Primitive inf = FreestreamState(2.0, 1.4, 0.05, 0.02);
  ResidualEvaluator residual(block, gas, scheme, inf);
  time::LuSgsSolver lusgs(residual);
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  const Conservative q = gas.ToConservative(inf);
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  std::vector<double> u_n = u, u_nm1 = u;
  const double dt = 0.05;
  double worst = 0.0;
  for (int step = 1; step <= 100; ++step) {
    block.SetPose(PoseAt(step * dt));
    time::PhysicalTimeTerms terms;
    terms.dt = dt;
    terms.u_n = &u_n;
    terms.u_nm1 = &u_nm1;
    for (int inner = 0; inner < 2; ++inner) {
      auto report = lusgs.Iterate(u, 5.0, &terms);
      ASSERT_TRUE(report.ok()) << report.status();
      worst = std::max(worst, report->residual);
    }
    u_nm1 = u_n;
    u_n = u;
  }
  EXPECT_LT(worst, 1e-12);
  double drift = 0.0;
  for (int k = 0; k < block.ck(); ++k) {
    for (int j = 0; j < block.cj(); ++j) {
      for (int i = 0; i < block.ci(); ++i) {
        const int64_t c = block.Cell(i, j, k);
        for (int m = 0; m < kVars; ++m) {
          drift = std::max(drift, std::abs(u[kVars * c + m] - q[m]));
        }
      }
    }
  }
  EXPECT_LT(drift, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(BothSchemes, FreestreamSchemeTest,
                         ::testing::Values(SchemeOptions::Flux::kStegerWarming,
                                           SchemeOptions::Flux::kRoe));

// Residual of the freestream, max |R|/V, over `steps` BDF2 steps of the
// given motion (two LU-SGS iterations each), and the drift of U.
void ExpectPreserved(FlowBlock& block, const Primitive& inf,
                     const std::function<RigidPose(double)>& pose_at) {
  const IdealGas gas{1.4};
  for (auto flux :
       {SchemeOptions::Flux::kStegerWarming, SchemeOptions::Flux::kRoe}) {
    SchemeOptions scheme;
    scheme.entropy_fix = 0.1;  // Harten's δ for Roe (the case default)
    scheme.flux = flux;
    ResidualEvaluator residual(block, gas, scheme, inf);
    time::LuSgsSolver lusgs(residual);
    std::vector<double> u(size_t(kVars * block.StoredCells()));
    const Conservative q = gas.ToConservative(inf);
    for (int64_t c = 0; c < block.StoredCells(); ++c) {
      for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
    }
    std::vector<double> u_n = u, u_nm1 = u;
    double worst = 0.0;
    for (int step = 1; step <= 100; ++step) {
      block.SetPose(pose_at(0.05 * step));
      time::PhysicalTimeTerms terms;
      terms.dt = 0.05;
      terms.u_n = &u_n;
      terms.u_nm1 = &u_nm1;
      auto report = lusgs.Iterate(u, 5.0, &terms);
      ASSERT_TRUE(report.ok()) << report.status();
      worst = std::max(worst, report->residual);
      u_nm1 = u_n;
      u_n = u;
    }
    EXPECT_LT(worst, 1e-12);
    for (int k = 0; k < block.ck(); ++k) {
      for (int j = 0; j < block.cj(); ++j) {
        for (int i = 0; i < block.ci(); ++i) {
          for (int m = 0; m < kVars; ++m) {
            ASSERT_NEAR(u[kVars * block.Cell(i, j, k) + m], q[m], 1e-12);
          }
        }
      }
    }
  }
}

// The axis (degenerate faces), symmetry planes, supersonic outflow and far
// field: a half-body cone grid pitching about an off-axis point in the
// pitch plane while plunging (the plane y = 0 stays itself), with far field
// in place of the wall — a wall moving through the fluid cannot keep it
// uniform, whatever the discretization.
TEST(FreestreamPreservationTest, AxisSymmetryOutflowFarFieldOnAPitchingCone) {
  auto body = geometry::MakeSharpCone({.half_angle_deg = 12.0, .length = 2.0});
  grid::BodyGridOptions o;
  o.axial = 12;
  o.circumferential = 8;
  o.normal = 12;
  o.wall_spacing = 0.02;
  o.growth_limit = 1.3;
  o.mach = 2.0;
  o.gamma = 1.4;
  auto grid = grid::GenerateBodyOfRevolutionGrid(**body, o);
  ASSERT_TRUE(grid.ok()) << grid.status();
  for (auto& patch : grid->patches) {
    if (patch.kind == grid::BoundaryKind::kWall)
      patch.kind = grid::BoundaryKind::kFarField;
  }
  FlowBlock block(grid->blocks[0], grid->patches,
                  Eigen::Vector3d(0.8, 0.0, 0.15));
  ExpectPreserved(block, FreestreamState(2.0, 1.4, 0.1, 0.0), [](double t) {
    RigidPose pose;
    const double theta = 0.15 * std::sin(0.8 * t);
    pose.rotation =
        Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
    pose.angular_velocity =
        Eigen::Vector3d(0.0, 0.15 * 0.8 * std::cos(0.8 * t), 0.0);
    pose.pivot = Eigen::Vector3d(0.8, 0.0, 0.15 + 0.05 * std::sin(0.8 * t));
    pose.velocity = Eigen::Vector3d(0.0, 0.0, 0.04 * std::cos(0.8 * t));
    return pose;
  });
}

// A slip wall, moving in its own plane (translation along it and rotation
// about its normal), under a flow parallel to it, with inflow, outflow,
// periodic and far-field faces.
TEST(FreestreamPreservationTest, WallMovingInItsPlane) {
  std::vector<grid::BoundaryPatch> patches = testing::OpenBoxPatches();
  patches[4].kind = grid::BoundaryKind::kWall;  // k_min: the plane z = 0
  FlowBlock block(testing::DistortedBox(10, 8, 6), patches,
                  Eigen::Vector3d(0.6, 0.5, 0.0));
  ExpectPreserved(block, FreestreamState(2.0, 1.4, 0.0, 0.1), [](double t) {
    RigidPose pose;
    const double psi = 0.2 * std::sin(t);
    pose.rotation =
        Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.2 * std::cos(t));
    pose.pivot = Eigen::Vector3d(0.6 + 0.1 * std::sin(t), 0.5, 0.0);
    pose.velocity = Eigen::Vector3d(0.1 * std::cos(t), 0.0, 0.0);
    return pose;
  });
}

}  // namespace
}  // namespace dynderiv::flow
