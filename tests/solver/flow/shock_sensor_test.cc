// The shock sensor's weights against Jameson's sensor worked by hand: none
// where the pressure is linear or smooth, Rusanov's flux in full beside a
// jump that compresses the flow and none beside one that expands it, only
// on the faces that lie along a shock, and a periodic seam's ghosts as
// their partners.
#include "solver/flow/shock_sensor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "solver/flow/flow_block.h"
#include "solver/grid/block_interface.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

constexpr int kCi = 10, kCj = 8, kCk = 6;

// The sensor's fields (ShockSensor::kFields a cell) of the patched box
// (periodic in j) for the pressure p(i, j, k) of every stored cell, ghosts
// included, ρ = 1 and the velocity velocity(i, j, k) (uniform unless
// given).
std::vector<double> Fields(
    const std::function<double(int, int, int)>& p,
    const std::function<Eigen::Vector3d(int, int, int)>& velocity =
        [](int, int, int) { return Eigen::Vector3d(1.0, 0.0, 0.0); }) {
  const grid::StructuredGrid g = testing::PatchedBox(kCi, kCj, kCk);
  const FlowBlock block(g.blocks[0], grid::BlockPatches(g, 0),
                        Eigen::Vector3d::Zero());
  std::vector<double> w(size_t(kVars * block.StoredCells()), 1.0);
  for (int k = -2; k < kCk + 2; ++k) {
    for (int j = -2; j < kCj + 2; ++j) {
      for (int i = -2; i < kCi + 2; ++i) {
        double* cell = w.data() + kVars * block.Cell(i, j, k);
        const Eigen::Vector3d u = velocity(i, j, k);
        cell[1] = u.x();
        cell[2] = u.y();
        cell[3] = u.z();
        cell[4] = p(i, j, k);
      }
    }
  }
  std::vector<double> fields(size_t(ShockSensor::kFields * block.StoredCells()),
                             -1.0);
  ShockSensor::Evaluate(block, w, fields);
  return fields;
}

// The weights alone, one a stored cell.
std::vector<double> Weights(
    const std::function<double(int, int, int)>& p,
    const std::function<Eigen::Vector3d(int, int, int)>& velocity =
        [](int, int, int) { return Eigen::Vector3d(1.0, 0.0, 0.0); }) {
  const std::vector<double> fields = Fields(p, velocity);
  std::vector<double> weight;
  for (size_t c = 0; c < fields.size(); c += ShockSensor::kFields) {
    weight.push_back(fields[c]);
  }
  return weight;
}

int64_t Cell(int i, int j, int k) {
  const int ni = kCi + 4, nj = kCj + 4;
  return (i + 2) + int64_t{ni} * ((j + 2) + int64_t{nj} * (k + 2));
}

TEST(ShockSensorTest, NoWeightWhereThePressureIsLinearOrSmooth) {
  const auto linear = Weights(
      [](int i, int j, int k) { return 1.0 + 0.1 * i - 0.05 * j + 0.2 * k; });
  // A resolved expansion, a factor of e over the box: ν ≈ (0.1)²/4.
  const auto smooth =
      Weights([](int i, int, int) { return std::exp(-0.1 * i); });
  for (int k = 0; k < kCk; ++k) {
    for (int j = 0; j < kCj; ++j) {
      for (int i = 0; i < kCi; ++i) {
        EXPECT_EQ(linear[Cell(i, j, k)], 0.0);
        EXPECT_EQ(smooth[Cell(i, j, k)], 0.0);
      }
    }
  }
}

// A normal shock's jump in x: the pressure doubles between i = 4 and 5 and
// the velocity halves (a compression of about 0.5 across each of the two
// cells, above kCompression).
double Doubling(int i, int, int) { return i < 5 ? 1.0 : 2.0; }

TEST(ShockSensorTest, FullWeightBesideACompressiveJump) {
  // ν = 1/5 at i = 4 (above kFull), 1/7 at i = 5, whose weight is the
  // smoothstep of (1/7 − 0.05)/0.1, and 0 further off.
  const auto weight = Weights(Doubling, [](int i, int, int) {
    return Eigen::Vector3d(i < 5 ? 2.0 : 1.0, 0.0, 0.0);
  });
  const double t = (1.0 / 7.0 - ShockSensor::kOnset) /
                   (ShockSensor::kFull - ShockSensor::kOnset);
  for (int k = 0; k < kCk; ++k) {
    for (int j = 0; j < kCj; ++j) {
      EXPECT_EQ(weight[Cell(3, j, k)], 0.0);
      EXPECT_EQ(weight[Cell(4, j, k)], 1.0);
      EXPECT_NEAR(weight[Cell(5, j, k)], t * t * (3.0 - 2.0 * t), 1e-15);
      EXPECT_EQ(weight[Cell(6, j, k)], 0.0);
    }
  }
}

TEST(ShockSensorTest, OnlyTheFacesAlongAShockTakeItsWeight) {
  // The compressive jump in x of the test above: the faces across it (i
  // faces, their normals near x) keep nearly all of Roe's flux, those along
  // it (j and k faces) take the cell's weight in full, and a face at 45°
  // lies between. Away from a shock no face takes any.
  const auto fields = Fields(Doubling, [](int i, int, int) {
    return Eigen::Vector3d(i < 5 ? 2.0 : 1.0, 0.0, 0.0);
  });
  const double* shocked = fields.data() + ShockSensor::kFields * Cell(4, 3, 2);
  const double* behind = fields.data() + ShockSensor::kFields * Cell(5, 3, 2);
  const double* ahead = fields.data() + ShockSensor::kFields * Cell(3, 3, 2);
  ASSERT_EQ(shocked[0], 1.0);
  // ∇p·h/p across the jump: about (1.5 − 1)/1 in the shocked cell, mostly
  // along x on the distorted box.
  const Eigen::Vector3d g(shocked[1], shocked[2], shocked[3]);
  EXPECT_GT(std::abs(g.x()), 0.3);
  EXPECT_LT(std::hypot(g.y(), g.z()), 0.2 * std::abs(g.x()));
  const Eigen::Vector3d across = g.normalized();
  const Eigen::Vector3d along = across.unitOrthogonal();
  EXPECT_LT(ShockSensor::FaceWeight(shocked, behind, across), 0.05);
  EXPECT_NEAR(ShockSensor::FaceWeight(shocked, ahead, along), 1.0, 1e-12);
  const double oblique =
      ShockSensor::FaceWeight(shocked, ahead, (across + along).normalized());
  EXPECT_GT(oblique, 0.45);
  EXPECT_LT(oblique, 0.55);
  const double* far = fields.data() + ShockSensor::kFields * Cell(8, 3, 2);
  EXPECT_EQ(ShockSensor::FaceWeight(ahead, far, along), 0.0);
}

TEST(ShockSensorTest, NoWeightBesideAJumpThatExpands) {
  // The same pressures with the velocity doubling instead: an expansion
  // too steep for the grid (as at a sphere–cone junction), not a shock.
  const auto weight = Weights(Doubling, [](int i, int, int) {
    return Eigen::Vector3d(i < 5 ? 1.0 : 2.0, 0.0, 0.0);
  });
  for (int k = 0; k < kCk; ++k) {
    for (int j = 0; j < kCj; ++j) {
      for (int i = 0; i < kCi; ++i) EXPECT_EQ(weight[Cell(i, j, k)], 0.0);
    }
  }
}

TEST(ShockSensorTest, ASeamsGhostsTakeTheirPartnersWeights) {
  // A compression across the seam: the cells at j = cj − 1 at three times
  // the pressure, flowing in +y at twice the speed into the cells at j = 0.
  // The seam's ghosts at j = −1 and cj are the cells at cj − 1 and 0.
  // Other ghosts keep what they held.
  const auto last = [](int j) { return (j + kCj) % kCj == kCj - 1; };
  const auto weight =
      Weights([&](int, int j, int) { return last(j) ? 3.0 : 1.0; },
              [&](int, int j, int) {
                return Eigen::Vector3d(0.0, last(j) ? 2.0 : 1.0, 0.0);
              });
  for (int k = 0; k < kCk; ++k) {
    for (int i = 0; i < kCi; ++i) {
      EXPECT_EQ(weight[Cell(i, -1, k)], weight[Cell(i, kCj - 1, k)]);
      EXPECT_EQ(weight[Cell(i, kCj, k)], weight[Cell(i, 0, k)]);
      EXPECT_EQ(weight[Cell(i, 0, k)], 1.0);
    }
  }
  EXPECT_EQ(weight[Cell(-1, 0, 0)], -1.0);
}

}  // namespace
}  // namespace dynderiv::flow
