#include "tests/solver/flow/flow_test_grids.h"

#include <cmath>

namespace dynderiv::flow::testing {

grid::StructuredBlock DistortedBox(int ci, int cj, int ck) {
  grid::StructuredBlock b(ci + 1, cj + 1, ck + 1);
  for (int k = 0; k <= ck; ++k) {
    for (int j = 0; j <= cj; ++j) {
      for (int i = 0; i <= ci; ++i) {
        const double x = 1.2 * i / ci, y = 1.0 * j / cj, z = 0.8 * k / ck;
        const double s =
            std::sin(M_PI * x) * std::sin(M_PI * y) * std::sin(1.25 * M_PI * z);
        b.SetPoint(i, j, k,
                   {x + 0.03 * s, y + 0.04 * s * std::cos(z), z + 0.02 * s});
      }
    }
  }
  return b;
}

std::vector<grid::BoundaryPatch> OpenBoxPatches() {
  using grid::BlockFace;
  return {{0, BlockFace::kIMin, grid::BoundaryKind::kSupersonicInflow},
          {0, BlockFace::kIMax, grid::BoundaryKind::kSupersonicOutflow},
          {0, BlockFace::kJMin, grid::BoundaryKind::kPeriodic},
          {0, BlockFace::kJMax, grid::BoundaryKind::kPeriodic},
          {0, BlockFace::kKMin, grid::BoundaryKind::kFarField},
          {0, BlockFace::kKMax, grid::BoundaryKind::kFarField}};
}

grid::StructuredGrid PatchedBox(int ci, int cj, int ck) {
  using grid::BlockFace;
  using grid::BoundaryKind;
  grid::StructuredGrid g;
  g.blocks.push_back(DistortedBox(ci, cj, ck));
  g.patches = {{0, BlockFace::kIMin, BoundaryKind::kSupersonicInflow},
               {0, BlockFace::kIMax, BoundaryKind::kSupersonicOutflow},
               {0, BlockFace::kJMin, BoundaryKind::kPeriodic},
               {0, BlockFace::kJMax, BoundaryKind::kPeriodic},
               {0, BlockFace::kKMin, BoundaryKind::kWall, {0, 0}, {5, -1}},
               {0, BlockFace::kKMin, BoundaryKind::kSymmetry, {5, 0}, {-1, -1}},
               {0, BlockFace::kKMax, BoundaryKind::kFarField}};
  return g;
}

grid::StructuredGrid Ramp(int ci, int ck, double ramp_deg) {
  grid::StructuredGrid g;
  g.blocks.emplace_back(ci + 1, 2, ck + 1);
  grid::StructuredBlock& b = g.blocks.back();
  const double slope = std::tan(ramp_deg * M_PI / 180.0);
  for (int k = 0; k <= ck; ++k) {
    for (int j = 0; j <= 1; ++j) {
      for (int i = 0; i <= ci; ++i) {
        const double x = -0.5 + 2.0 * i / ci;
        const double wall = x > 0.0 ? x * slope : 0.0;
        // j runs towards −z so that (i, j, k) = (x, −z, y) is right-handed.
        b.SetPoint(i, j, k, {x, wall + (1.6 - wall) * k / ck, -0.1 * j});
      }
    }
  }
  using grid::BlockFace;
  g.patches = {{0, BlockFace::kIMin, grid::BoundaryKind::kSupersonicInflow},
               {0, BlockFace::kIMax, grid::BoundaryKind::kSupersonicOutflow},
               {0, BlockFace::kJMin, grid::BoundaryKind::kSymmetry},
               {0, BlockFace::kJMax, grid::BoundaryKind::kSymmetry},
               {0, BlockFace::kKMin, grid::BoundaryKind::kWall},
               {0, BlockFace::kKMax, grid::BoundaryKind::kFarField}};
  return g;
}

grid::StructuredGrid PeriodicSquare(int n) {
  grid::StructuredGrid g;
  g.blocks.emplace_back(n + 1, 2, n + 1);
  grid::StructuredBlock& b = g.blocks.back();
  const double h = 10.0 / n;
  for (int k = 0; k <= n; ++k) {
    for (int j = 0; j <= 1; ++j) {
      for (int i = 0; i <= n; ++i) {
        b.SetPoint(i, j, k, {-5.0 + h * i, -5.0 + h * k, -h * j});
      }
    }
  }
  using grid::BlockFace;
  g.patches = {{0, BlockFace::kIMin, grid::BoundaryKind::kPeriodic},
               {0, BlockFace::kIMax, grid::BoundaryKind::kPeriodic},
               {0, BlockFace::kJMin, grid::BoundaryKind::kSymmetry},
               {0, BlockFace::kJMax, grid::BoundaryKind::kSymmetry},
               {0, BlockFace::kKMin, grid::BoundaryKind::kPeriodic},
               {0, BlockFace::kKMax, grid::BoundaryKind::kPeriodic}};
  return g;
}

grid::StructuredGrid WallChannel(int nk, double height, double growth) {
  const int ni = 4;
  grid::StructuredGrid g;
  g.blocks.emplace_back(ni + 1, 2, nk + 1);
  grid::StructuredBlock& b = g.blocks.back();
  std::vector<double> y(nk + 1, 0.0);
  for (int k = 1; k <= nk; ++k) y[k] = y[k - 1] + std::pow(growth, k - 1);
  for (double& v : y) v *= height / y[nk];
  for (int k = 0; k <= nk; ++k) {
    for (int j = 0; j <= 1; ++j) {
      for (int i = 0; i <= ni; ++i) {
        b.SetPoint(i, j, k, {0.5 * i / ni, y[k], -0.1 * j});
      }
    }
  }
  using grid::BlockFace;
  using grid::BoundaryKind;
  g.patches = {{0, BlockFace::kIMin, BoundaryKind::kPeriodic},
               {0, BlockFace::kIMax, BoundaryKind::kPeriodic},
               {0, BlockFace::kJMin, BoundaryKind::kSymmetry},
               {0, BlockFace::kJMax, BoundaryKind::kSymmetry},
               {0, BlockFace::kKMin, BoundaryKind::kWall},
               {0, BlockFace::kKMax, BoundaryKind::kWall}};
  return g;
}

}  // namespace dynderiv::flow::testing
