#include "solver/flow/boundary_conditions.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace dynderiv::flow {
namespace {

void Store(const IdealGas& gas, const Primitive& w, double* u) {
  const Conservative c = gas.ToConservative(w);
  for (int m = 0; m < kVars; ++m) u[m] = c[m];
}

// Velocity mirrored about the face plane in the frame of the moving face.
Primitive Mirror(const Primitive& w, const Eigen::Vector3d& n,
                 const Eigen::Vector3d& face_velocity) {
  const Eigen::Vector3d rel = Eigen::Vector3d(w[1], w[2], w[3]) - face_velocity;
  const Eigen::Vector3d mirrored = rel - 2.0 * rel.dot(n) * n + face_velocity;
  return {w[0], mirrored.x(), mirrored.y(), mirrored.z(), w[4]};
}

// The no-slip ghost of inside state `w`: velocity 2·v_w − v, temperature
// kept (θ_w = 0, adiabatic) or 2θ_w − θ (isothermal; floored at θ_w/2
// where the inside cell is more than 1.5 θ_w, so the ghost stays a gas),
// pressure `p` (the inside one with the wall's normal momentum balance).
Primitive NoSlip(const Primitive& w, const Eigen::Vector3d& wall_velocity,
                 double theta_wall, double p) {
  const Eigen::Vector3d v =
      2.0 * wall_velocity - Eigen::Vector3d(w[1], w[2], w[3]);
  const double theta = w[4] / w[0];
  const double ghost_theta =
      theta_wall > 0.0 ? std::max(2.0 * theta_wall - theta, 0.5 * theta_wall)
                       : theta;
  return {p / ghost_theta, v.x(), v.y(), v.z(), p};
}

// Riemann-invariant state at a far-field face; n points out of the domain.
Primitive FarFieldState(const IdealGas& gas, const Primitive& inside,
                        const Primitive& outside, const Eigen::Vector3d& n,
                        double grid_speed) {
  const double g = gas.gamma;
  const Eigen::Vector3d ui(inside[1], inside[2], inside[3]);
  const Eigen::Vector3d uo(outside[1], outside[2], outside[3]);
  const double ci = gas.SoundSpeed(inside), co = gas.SoundSpeed(outside);
  const double ti = ui.dot(n) - grid_speed, to = uo.dot(n) - grid_speed;
  if (ti <= -ci) return outside;  // supersonic inflow
  if (ti >= ci) return inside;    // supersonic outflow
  const double r_plus = ti + 2.0 * ci / (g - 1.0);
  const double r_minus = to - 2.0 * co / (g - 1.0);
  const double theta = 0.5 * (r_plus + r_minus);
  const double c = 0.25 * (g - 1.0) * (r_plus - r_minus);
  const Primitive& up = theta < 0.0 ? outside : inside;  // upstream side
  const Eigen::Vector3d uu(up[1], up[2], up[3]);
  const double entropy = up[4] / std::pow(up[0], g);
  const Eigen::Vector3d u = uu + (theta + grid_speed - uu.dot(n)) * n;
  const double rho = std::pow(c * c / (g * entropy), 1.0 / (g - 1.0));
  return {rho, u.x(), u.y(), u.z(), rho * c * c / g};
}

}  // namespace

std::vector<BoundaryRow> BoundaryRows(const FlowBlock& block,
                                      const grid::BoundaryPatch& patch) {
  const int face = static_cast<int>(patch.face);
  const int d = face / 2;
  const bool max_side = face % 2 == 1;
  const int cells[3] = {block.ci(), block.cj(), block.ck()};
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  const FaceSet& faces = block.Faces(d);
  std::vector<BoundaryRow> rows;
  const int a0 = patch.begin[0], b0 = patch.begin[1];
  const int a1 = patch.end[0] < 0 ? cells[t1] : patch.end[0];
  const int b1 = patch.end[1] < 0 ? cells[t2] : patch.end[1];
  rows.reserve(size_t(std::max(0, a1 - a0)) * std::max(0, b1 - b0));
  for (int b = b0; b < b1; ++b) {
    for (int a = a0; a < a1; ++a) {
      auto at = [&](int along) {
        int ijk[3];
        ijk[d] = along;
        ijk[t1] = a;
        ijk[t2] = b;
        return std::array<int, 3>{ijk[0], ijk[1], ijk[2]};
      };
      auto cell = [&](int along) {
        const auto c = at(along);
        return block.Cell(c[0], c[1], c[2]);
      };
      const int n = cells[d];
      BoundaryRow row;
      row.d = d;
      const auto f = at(max_side ? n : 0);
      row.face = faces.Index(f[0], f[1], f[2]);
      row.outward = max_side ? 1.0 : -1.0;
      for (int l = 0; l < 2; ++l) {
        // A direction one cell thick (2-D grids) has a single interior
        // layer: it stands in for the second one too.
        const int depth = std::min(l, n - 1);
        const int inside = max_side ? n - 1 - depth : depth;
        row.inside[l] = cell(inside);
        row.ghost[l] = cell(max_side ? n + l : -1 - l);
        row.opposite[l] = cell(max_side ? depth : n - 1 - depth);
        const auto c = at(inside);
        row.depth[l] = std::abs(
            (faces.centre0[row.face] - block.CentreReference(c[0], c[1], c[2]))
                .dot(faces.normal0[row.face]));
      }
      rows.push_back(row);
    }
  }
  return rows;
}

void GhostStates(const FlowBlock& block, const IdealGas& gas,
                 const Primitive& freestream, grid::BoundaryKind kind,
                 const BoundaryRow& row, const double* i0, const double* i1,
                 const double* o0, const double* o1, double* g0, double* g1,
                 const WallCondition& wall) {
  const FaceSet& faces = block.Faces(row.d);
  switch (kind) {
    case grid::BoundaryKind::kInterface:
      // The donor block's cells, copied in by InterfaceExchange before the
      // residual (interface_exchange.h).
      break;
    case grid::BoundaryKind::kPeriodic:
      for (int m = 0; m < kVars; ++m) {
        g0[m] = o0[m];
        g1[m] = o1[m];
      }
      break;
    case grid::BoundaryKind::kAxis:
    case grid::BoundaryKind::kSupersonicOutflow:
      for (int m = 0; m < kVars; ++m) g0[m] = g1[m] = i0[m];
      break;
    case grid::BoundaryKind::kPressureOutlet: {
      // The static-pressure outlet of SU2 (OUTLET) and CFL3D (BC 2002):
      // where the flow leaves subsonically one characteristic enters, and
      // it brings p∞; the rest comes from inside. A boundary layer leaves
      // through it as it is, where the far field's Riemann invariants
      // would impose the freestream's velocity on it.
      const Eigen::Vector3d n = row.outward * faces.normal[row.face];
      Primitive w = gas.ToPrimitive(i0);
      const double un = Eigen::Vector3d(w[1], w[2], w[3]).dot(n) -
                        row.outward * faces.grid_speed[row.face];
      if (un < gas.SoundSpeed(w)) w[4] = freestream[4];
      Store(gas, w, g0);
      Store(gas, w, g1);
      break;
    }
    case grid::BoundaryKind::kSupersonicInflow:
      Store(gas, freestream, g0);
      Store(gas, freestream, g1);
      break;
    case grid::BoundaryKind::kFarField: {
      const Eigen::Vector3d n = row.outward * faces.normal[row.face];
      const Primitive b =
          FarFieldState(gas, gas.ToPrimitive(i0), freestream, n,
                        row.outward * faces.grid_speed[row.face]);
      Store(gas, b, g0);
      Store(gas, b, g1);
      break;
    }
    case grid::BoundaryKind::kWall:
    case grid::BoundaryKind::kSymmetry: {
      const Eigen::Vector3d n = faces.normal[row.face];
      const Eigen::Vector3d& x0 = faces.centre0[row.face];
      const Eigen::Vector3d v = block.GridVelocity(x0);
      const bool no_slip = kind == grid::BoundaryKind::kWall && wall.no_slip;
      Primitive w0 = gas.ToPrimitive(i0);
      Primitive w1 = gas.ToPrimitive(i1);
      if (kind == grid::BoundaryKind::kWall) {
        // p_ghost = p_inside + ∂p/∂n_out · 2·depth, ∂p/∂n_out = −ρ a·n_out.
        const double an = row.outward * block.GridAcceleration(x0).dot(n);
        const double p0 = w0[4] - 2.0 * row.depth[0] * w0[0] * an;
        const double p1 = w1[4] - 2.0 * row.depth[1] * w1[0] * an;
        if (no_slip) {
          const Eigen::Vector3d vw =
              v + block.pose().rotation * wall.surface_velocity;
          w0 = NoSlip(w0, vw, wall.theta, p0);
          w1 = NoSlip(w1, vw, wall.theta, p1);
        } else {
          w0 = Mirror(w0, n, v);
          w1 = Mirror(w1, n, v);
          w0[4] = p0;
          w1[4] = p1;
        }
      } else {
        w0 = Mirror(w0, n, v);
        w1 = Mirror(w1, n, v);
      }
      Store(gas, w0, g0);
      Store(gas, w1, g1);
      break;
    }
  }
}

void ApplyBoundaryConditions(const FlowBlock& block, const IdealGas& gas,
                             const Primitive& freestream,
                             const std::vector<grid::BoundaryKind>& kinds,
                             const std::vector<std::vector<BoundaryRow>>& rows,
                             std::vector<double>& u,
                             const std::vector<WallCondition>* walls) {
  double* q = u.data();
  const WallCondition slip;
  for (size_t p = 0; p < kinds.size(); ++p) {
    const grid::BoundaryKind kind = kinds[p];
    const std::vector<BoundaryRow>& patch_rows = rows[p];
    const WallCondition& wall = walls != nullptr ? (*walls)[p] : slip;
#pragma omp parallel for schedule(dynamic, 16)
    for (size_t r = 0; r < patch_rows.size(); ++r) {
      const BoundaryRow& row = patch_rows[r];
      GhostStates(block, gas, freestream, kind, row, q + kVars * row.inside[0],
                  q + kVars * row.inside[1], q + kVars * row.opposite[0],
                  q + kVars * row.opposite[1], q + kVars * row.ghost[0],
                  q + kVars * row.ghost[1], wall);
    }
  }
}

}  // namespace dynderiv::flow
