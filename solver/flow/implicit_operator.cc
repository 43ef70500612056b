#include "solver/flow/implicit_operator.h"

#include <cmath>

#include "solver/flow/boundary_conditions.h"
#include "solver/flow/face_flux.h"

namespace dynderiv::flow {
namespace {

using Vector5 = Eigen::Matrix<double, 5, 1>;

Primitive PrimitiveAt(const double* w) {
  return {w[0], w[1], w[2], w[3], w[4]};
}

// Where the residual blends Rusanov's flux into Roe's (carbuncle_fix) with
// `weight`, the dissipation the operator carries blends the same way:
// (1 − w)|Â| + w·S·I, S = |Θ̃| + ã at Roe's average `a` (Rusanov's
// dissipation with its wave speed frozen). Left at Roe's |Â|, the shock's
// cells were under-damped in the operator: the blunt cone's RANS free
// vibration stopped 12 of 170 steps at the inner cap (none with it), and
// Newton on the coarse Euler blunt cone at α 1° fell 1.0 order in 400
// iterations (4.7 with it; docs/viscous_flow.md).
void BlendRusanovDissipation(double weight, const WaveState& a,
                             const FaceFrame& frame, FluxJacobian& abs) {
  if (weight <= 0.0) return;
  const double speed = std::abs(a.un - frame.grid_speed) + a.c;
  abs *= 1.0 - weight;
  abs.diagonal().array() += weight * speed;
}

}  // namespace

ImplicitOperator::ImplicitOperator(const ResidualEvaluator& residual)
    : residual_(residual), block_(residual.block()) {
  for (int d = 0; d < 3; ++d) {
    const size_t faces = block_.Faces(d).area.size();
    left_[d].assign(faces, StoredJacobian::Zero());
    right_[d].assign(faces, StoredJacobian::Zero());
  }
  const auto& kinds = residual.boundary_kinds();
  const auto& patches = block_.patches();
  for (int d = 0; d < 3; ++d) {
    bool low = false, high = false;
    for (size_t p = 0; p < kinds.size(); ++p) {
      if (kinds[p] != grid::BoundaryKind::kPeriodic) continue;
      const int face = static_cast<int>(patches[p].face);
      if (face / 2 != d) continue;
      (face % 2 == 0 ? low : high) = true;
    }
    periodic_[d] = low && high;
  }
}

void ImplicitOperator::LinearizeInteriorFaces(int d) {
  const FaceSet& faces = block_.Faces(d);
  const int64_t s = block_.Stride(d);
  const double* w = residual_.primitive().data();
  const IdealGas gas = residual_.gas();
  const SchemeOptions& scheme = residual_.scheme();
  const bool roe = scheme.flux == SchemeOptions::Flux::kRoe;
  const ViscousFluxes* viscous = residual_.viscous();
  const bool fix = !residual_.shock_fields().empty();
  std::vector<StoredJacobian>& left = left_[d];
  std::vector<StoredJacobian>& right = right_[d];
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < faces.nk; ++k) {
    for (int j = 0; j < faces.nj; ++j) {
      for (int i = 0; i < faces.ni; ++i) {
        const int64_t e = faces.Index(i, j, k);
        const double area = faces.area[e];
        if (area == 0.0) {
          left[e].setZero();
          right[e].setZero();
          continue;
        }
        const int64_t c1 = block_.Cell(i, j, k);
        const Primitive wl = PrimitiveAt(w + kVars * (c1 - s));
        const Primitive wr = PrimitiveAt(w + kVars * c1);
        const Eigen::Vector3d& n = faces.normal[e];
        const FaceFrame frame{n.x(), n.y(), n.z(), faces.grid_speed[e]};
        if (roe) {
          const WaveState a = RoeAverage(gas, wl, wr, frame);
          const Primitive average{a.rho, a.u, a.v, a.w,
                                  a.rho * a.c2 / gas.gamma};
          FluxJacobian abs = AbsoluteFluxJacobian(
              gas, average, frame, scheme.entropy_fix, scheme.fix_linear_waves);
          if (fix) {
            BlendRusanovDissipation(residual_.ShockFaceWeight(c1 - s, c1, n), a,
                                    frame, abs);
          }
          left[e] = ((0.5 * area) * (EulerFluxJacobian(gas, wl, frame) + abs))
                        .cast<float>();
          right[e] = ((0.5 * area) * (EulerFluxJacobian(gas, wr, frame) - abs))
                         .cast<float>();
        } else {
          left[e] =
              (area * StegerWarmingJacobian(gas, wl, frame, 1.0)).cast<float>();
          right[e] = (area * StegerWarmingJacobian(gas, wr, frame, -1.0))
                         .cast<float>();
        }
        if (viscous != nullptr) {
          const Conservative ql = gas.ToConservative(wl);
          const Conservative qr = gas.ToConservative(wr);
          FluxJacobian vl, vr;
          viscous->ThinLayerJacobians(d, e, ql.data(), qr.data(), vl, vr);
          left[e] += vl.cast<float>();
          right[e] += vr.cast<float>();
        }
      }
    }
  }
}

void ImplicitOperator::LinearizeBoundaryFaces(const std::vector<double>& u) {
  const IdealGas gas = residual_.gas();
  const SchemeOptions& scheme = residual_.scheme();
  const Primitive& freestream = residual_.freestream();
  const auto& kinds = residual_.boundary_kinds();
  const auto& rows = residual_.boundary_rows();
  const auto& walls = residual_.wall_conditions();
  const ViscousFluxes* viscous = residual_.viscous();
  const bool fix = !residual_.shock_fields().empty();
  const double* q = u.data();
  for (size_t p = 0; p < kinds.size(); ++p) {
    const grid::BoundaryKind kind = kinds[p];
    const WallCondition& wall = walls[p];
    // A periodic face is an interior face whose outside cell is the ghost
    // copy of the cell at the other end: LinearizeInteriorFaces has it. So
    // is an interface face, whose outside cell is the donor block's: its
    // outside block is lagged (Apply never reaches past the block), which
    // makes the implicit operator block-Jacobi across blocks.
    if (kind == grid::BoundaryKind::kPeriodic ||
        kind == grid::BoundaryKind::kInterface) {
      continue;
    }
    const std::vector<BoundaryRow>& patch_rows = rows[p];
#pragma omp parallel for schedule(dynamic, 16)
    for (size_t r = 0; r < patch_rows.size(); ++r) {
      const BoundaryRow& row = patch_rows[r];
      const FaceSet& faces = block_.Faces(row.d);
      const double area = faces.area[row.face];
      StoredJacobian& inside_block =
          row.outward > 0.0 ? left_[row.d][row.face] : right_[row.d][row.face];
      StoredJacobian& outside_block =
          row.outward > 0.0 ? right_[row.d][row.face] : left_[row.d][row.face];
      outside_block.setZero();
      inside_block.setZero();
      if (area == 0.0) continue;
      const Eigen::Vector3d& n = faces.normal[row.face];
      const FaceFrame frame{n.x(), n.y(), n.z(), faces.grid_speed[row.face]};
      const double* i1 = q + kVars * row.inside[1];
      // The residual's blend on this face, its weight frozen.
      const double weight =
          fix ? residual_.ShockFaceWeight(row.inside[0], row.ghost[0], n) : 0.0;
      // The whole first-order flux of the face as a function of the cell
      // inside.
      auto flux = [&](const double* i0, double* f) {
        double g0[kVars], g1[kVars];
        GhostStates(block_, gas, freestream, kind, row, i0, i1, i0, i1, g0, g1,
                    wall);
        const Primitive inside = gas.ToPrimitive(i0);
        const Primitive ghost = gas.ToPrimitive(g0);
        const Primitive& left = row.outward > 0.0 ? inside : ghost;
        const Primitive& right = row.outward > 0.0 ? ghost : inside;
        SchemeFlux(gas, scheme, left, right, frame, area, f);
        BlendRusanovFlux(gas, left, right, frame, area, weight, f);
        if (kind == grid::BoundaryKind::kWall) {
          ImpermeableWallFlux(n, frame.grid_speed, area, f);
        }
        if (viscous != nullptr) {
          double fv[kVars];
          if (row.outward > 0.0) {
            viscous->ThinLayerFlux(row.d, row.face, i0, g0, fv);
          } else {
            viscous->ThinLayerFlux(row.d, row.face, g0, i0, fv);
          }
          for (int m = 0; m < kVars; ++m) f[m] += fv[m];
        }
      };
      inside_block =
          CentralDifferenceJacobian(gas, q + kVars * row.inside[0], flux)
              .cast<float>();
    }
  }
}

void ImplicitOperator::Linearize(const std::vector<double>& u) {
  for (int d = 0; d < 3; ++d) LinearizeInteriorFaces(d);
  LinearizeBoundaryFaces(u);
}

void ImplicitOperator::Apply(const std::vector<double>& v,
                             std::vector<double>& out) const {
  const int n[3] = {block_.ci(), block_.cj(), block_.ck()};
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        const int ijk[3] = {i, j, k};
        const int64_t c = block_.Cell(i, j, k);
        const Eigen::Map<const Vector5> vc(v.data() + kVars * c);
        Vector5 sum = Vector5::Zero();
        for (int d = 0; d < 3; ++d) {
          const int64_t s = block_.Stride(d);
          const auto [down, up] = block_.CellFaces(d, i, j, k);
          sum += (Left(d, up) - Right(d, down)) * vc;
          const bool last = ijk[d] == n[d] - 1, first = ijk[d] == 0;
          if (!last || periodic_[d]) {
            const int64_t nb = last ? c - (n[d] - 1) * s : c + s;
            sum +=
                Right(d, up) * Eigen::Map<const Vector5>(v.data() + kVars * nb);
          }
          if (!first || periodic_[d]) {
            const int64_t nb = first ? c + (n[d] - 1) * s : c - s;
            sum -= Left(d, down) *
                   Eigen::Map<const Vector5>(v.data() + kVars * nb);
          }
        }
        Eigen::Map<Vector5>(out.data() + kVars * c) = sum;
      }
    }
  }
}

size_t ImplicitOperator::MemoryBytes() const {
  size_t bytes = 0;
  for (int d = 0; d < 3; ++d) {
    bytes +=
        (left_[d].capacity() + right_[d].capacity()) * sizeof(StoredJacobian);
  }
  return bytes;
}

}  // namespace dynderiv::flow
