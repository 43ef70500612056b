#include "solver/flow/residual.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "solver/flow/euler_flux.h"
#include "solver/flow/face_flux.h"
#include "solver/flow/shock_sensor.h"

namespace dynderiv::flow {
namespace {

// The unlimited fully upwind (κ = −1) slope.
inline double Upwind(double a, double /*b*/) { return a; }

template <typename Limiter>
void Reconstruct(const double* wm, const double* w0, const double* w1,
                 const double* w2, Limiter limiter, Primitive& left,
                 Primitive& right) {
  for (int m = 0; m < kVars; ++m) {
    const double d0 = w0[m] - wm[m], d1 = w1[m] - w0[m], d2 = w2[m] - w1[m];
    left[m] = w0[m] + 0.5 * limiter(d0, d1);
    right[m] = w1[m] - 0.5 * limiter(d2, d1);
  }
}

}  // namespace

ResidualEvaluator::ResidualEvaluator(const FlowBlock& block,
                                     const IdealGas& gas,
                                     const SchemeOptions& scheme,
                                     const Primitive& freestream)
    : block_(block), gas_(gas), scheme_(scheme), freestream_(freestream) {
  w_.assign(size_t(kVars * block.StoredCells()), 0.0);
  for (int d = 0; d < 3; ++d) {
    flux_[d].assign(kVars * block.Faces(d).area.size(), 0.0);
    lambda_[d].assign(block.Faces(d).area.size(), 0.0);
  }
  for (const grid::BoundaryPatch& patch : block.patches()) {
    kinds_.push_back(patch.kind);
    rows_.push_back(BoundaryRows(block, patch));
  }
  walls_.assign(kinds_.size(), WallCondition());
  if (scheme.carbuncle_fix && scheme.flux == SchemeOptions::Flux::kRoe) {
    shock_fields_.assign(size_t(ShockSensor::kFields * block.StoredCells()),
                         0.0);
  }
}

void ResidualEvaluator::SetViscous(const ViscousModel& model) {
  for (size_t p = 0; p < kinds_.size(); ++p) {
    if (kinds_[p] != grid::BoundaryKind::kWall) continue;
    walls_[p].no_slip = true;
    walls_[p].theta = model.WallTheta();
  }
  BuildViscousFluxes(model);
}

void ResidualEvaluator::SetWallCondition(size_t patch,
                                         const WallCondition& wall) {
  assert(viscous_ != nullptr && kinds_[patch] == grid::BoundaryKind::kWall);
  walls_[patch] = wall;
  BuildViscousFluxes(viscous_->model());
}

void ResidualEvaluator::BuildViscousFluxes(const ViscousModel& model) {
  std::array<std::vector<int64_t>, 3> adiabatic;
  for (size_t p = 0; p < kinds_.size(); ++p) {
    if (!walls_[p].no_slip || walls_[p].theta > 0.0) continue;
    for (const BoundaryRow& row : rows_[p]) {
      adiabatic[row.d].push_back(row.face);
    }
  }
  viscous_ = std::make_unique<ViscousFluxes>(block_, gas_, model, adiabatic);
  if (turbulence_) viscous_->SetEddyViscosity(&eddy_);
}

void ResidualEvaluator::SetTurbulence(std::vector<double> wall_distance) {
  assert(viscous_ != nullptr);
  turbulence_ = std::make_unique<SpalartAllmaras>(
      block_, gas_, viscous_->model(), std::move(wall_distance), kinds_, rows_,
      walls_);
  for (int d = 0; d < 3; ++d) {
    eddy_[d].assign(block_.Faces(d).area.size(), 0.0);
  }
  viscous_->SetEddyViscosity(&eddy_);
}

size_t ResidualEvaluator::StateSize() const {
  return size_t((kVars + (turbulence_ ? 1 : 0)) * block_.StoredCells());
}

std::vector<double> ResidualEvaluator::UniformState(
    const Conservative& q) const {
  std::vector<double> u(StateSize(), SpalartAllmaras::kFreestreamNuTilde);
  for (int64_t c = 0; c < block_.StoredCells(); ++c) {
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  return u;
}

void ResidualEvaluator::UpdateGhostsAndPrimitive(std::vector<double>& u) {
  ApplyBoundaryConditions(u);
  const int64_t stored = block_.StoredCells();
  const double* q = u.data();
  double* w = w_.data();
  const IdealGas gas = gas_;
#pragma omp parallel for schedule(dynamic, 2048)
  for (int64_t c = 0; c < stored; ++c) {
    const Primitive p = gas.ToPrimitive(q + kVars * c);
    for (int m = 0; m < kVars; ++m) w[kVars * c + m] = p[m];
  }
  if (turbulence_) {
    double* nu = u.data() + kVars * stored;
    turbulence_->FillGhosts(w_, nu);
    turbulence_->FaceEddyViscosity(w_, nu, eddy_);
  }
}

void ResidualEvaluator::UpdateGradients(std::vector<double>& u) {
  UpdateGhostsAndPrimitive(u);
  if (viscous_) viscous_->CellGradients(w_);
  if (!shock_fields_.empty()) ShockSensor::Evaluate(block_, w_, shock_fields_);
  if (turbulence_) {
    turbulence_->CellGradients(w_, u.data() + kVars * block_.StoredCells());
  }
}

void ResidualEvaluator::ApplyBoundaryConditions(std::vector<double>& u) {
  flow::ApplyBoundaryConditions(block_, gas_, freestream_, kinds_, rows_, u,
                                &walls_);
}

void ResidualEvaluator::ComputeFaceFluxes(int d) {
  const FaceSet& faces = block_.Faces(d);
  const int64_t s = block_.Stride(d);
  const double* w = w_.data();
  double* flux = flux_[d].data();
  double* lambda = lambda_[d].data();
  const SchemeOptions scheme = scheme_;
  const IdealGas gas = gas_;
  const bool fix = !shock_fields_.empty();
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < faces.nk; ++k) {
    for (int j = 0; j < faces.nj; ++j) {
      for (int i = 0; i < faces.ni; ++i) {
        const int64_t e = faces.Index(i, j, k);
        const double area = faces.area[e];
        double* f = flux + kVars * e;
        if (area == 0.0) {  // the axis: no flux, no wave speed
          for (int m = 0; m < kVars; ++m) f[m] = 0.0;
          lambda[e] = 0.0;
          continue;
        }
        const int64_t c1 = block_.Cell(i, j, k);
        const double* wm = w + kVars * (c1 - 2 * s);
        const double* w0 = w + kVars * (c1 - s);
        const double* w1 = w + kVars * c1;
        const double* w2 = w + kVars * (c1 + s);
        Primitive left, right;
        if (scheme.second_order) {
          if (scheme.limiter == SchemeOptions::Limiter::kMinmod) {
            Reconstruct(wm, w0, w1, w2, Minmod, left, right);
          } else if (scheme.limiter == SchemeOptions::Limiter::kVanAlbada) {
            Reconstruct(wm, w0, w1, w2, VanAlbada, left, right);
          } else {
            Reconstruct(wm, w0, w1, w2, Upwind, left, right);
          }
          // Positivity: fall back to first order on this face.
          if (!(left[0] > 0.0 && left[4] > 0.0 && right[0] > 0.0 &&
                right[4] > 0.0)) {
            for (int m = 0; m < kVars; ++m) {
              left[m] = w0[m];
              right[m] = w1[m];
            }
          }
        } else {
          for (int m = 0; m < kVars; ++m) {
            left[m] = w0[m];
            right[m] = w1[m];
          }
        }
        const Eigen::Vector3d& n = faces.normal[e];
        const FaceFrame frame{n.x(), n.y(), n.z(), faces.grid_speed[e]};
        SchemeFlux(gas, scheme, left, right, frame, area, f);
        if (fix) {
          BlendRusanovFlux(gas, left, right, frame, area,
                           ShockFaceWeight(c1 - s, c1, n), f);
        }
        // Spectral radius from the mean of the two cell states.
        const double rho = 0.5 * (w0[0] + w1[0]), p = 0.5 * (w0[4] + w1[4]);
        const double un =
            0.5 * ((w0[1] + w1[1]) * n.x() + (w0[2] + w1[2]) * n.y() +
                   (w0[3] + w1[3]) * n.z());
        lambda[e] =
            (std::abs(un - frame.grid_speed) + std::sqrt(gas.gamma * p / rho)) *
            area;
      }
    }
  }
}

void ResidualEvaluator::Evaluate(std::vector<double>& u,
                                 std::vector<double>& r) {
  UpdateGhostsAndPrimitive(u);
  if (!shock_fields_.empty()) ShockSensor::Evaluate(block_, w_, shock_fields_);
  for (int d = 0; d < 3; ++d) ComputeFaceFluxes(d);

  // Walls: exactly impermeable. The pressure is the normal momentum flux
  // the scheme computed (the Riemann-solver compression included).
  wall_faces_.clear();
  for (size_t p = 0; p < kinds_.size(); ++p) {
    if (kinds_[p] != grid::BoundaryKind::kWall) continue;
    for (const BoundaryRow& row : rows_[p]) {
      const FaceSet& faces = block_.Faces(row.d);
      double* f = flux_[row.d].data() + kVars * row.face;
      const double area = faces.area[row.face];
      if (area == 0.0) continue;
      const double pw = ImpermeableWallFlux(
          faces.normal[row.face], faces.grid_speed[row.face], area, f);
      wall_faces_.push_back({row.d, row.face, row.outward, pw});
    }
  }
  if (viscous_) {
    viscous_->Apply(w_, flux_, lambda_);
    // What the viscous fluxes took from the wall faces' pressure flux is
    // the stress the loads integrate, and, less the stress's work on the
    // moving wall, the heat flux.
    size_t next = 0;
    for (size_t p = 0; p < kinds_.size(); ++p) {
      if (kinds_[p] != grid::BoundaryKind::kWall) continue;
      const Eigen::Vector3d surface =
          block_.pose().rotation * walls_[p].surface_velocity;
      for (const BoundaryRow& row : rows_[p]) {
        const FaceSet& faces = block_.Faces(row.d);
        const double area = faces.area[row.face];
        if (area == 0.0) continue;
        WallFace& wall = wall_faces_[next++];
        const double* f = flux_[row.d].data() + kVars * row.face;
        const Eigen::Vector3d& n = faces.normal[row.face];
        wall.viscous_stress =
            wall.pressure * n - Eigen::Vector3d(f[1], f[2], f[3]) / area;
        const Eigen::Vector3d v_wall =
            block_.GridVelocity(faces.centre0[row.face]) + surface;
        wall.heat_flux = f[4] / area -
                         wall.pressure * faces.grid_speed[row.face] +
                         wall.viscous_stress.dot(v_wall);
        const Eigen::Vector3d tau_wall =
            wall.viscous_stress - wall.viscous_stress.dot(n) * n;
        const double* inside = w_.data() + kVars * row.inside[0];
        const ViscousModel& model = viscous_->model();
        const double theta_wall =
            walls_[p].theta > 0.0 ? walls_[p].theta : inside[4] / inside[0];
        // ρ_w at the wall's pressure and temperature.
        const double rho_wall = inside[4] / theta_wall;
        wall.y_plus = std::sqrt(rho_wall * tau_wall.norm()) * model.reynolds *
                      2.0 * row.depth[0] / model.Viscosity(theta_wall);
      }
    }
  }

  const int ci = block_.ci(), cj = block_.cj(), ck = block_.ck();
  const FaceSet &fi = block_.Faces(0), &fj = block_.Faces(1),
                &fk = block_.Faces(2);
  const double *xi = flux_[0].data(), *xj = flux_[1].data(),
               *xk = flux_[2].data();
  double* res = r.data();
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const double* a0 = xi + kVars * fi.Index(i, j, k);
        const double* a1 = xi + kVars * fi.Index(i + 1, j, k);
        const double* b0 = xj + kVars * fj.Index(i, j, k);
        const double* b1 = xj + kVars * fj.Index(i, j + 1, k);
        const double* c0 = xk + kVars * fk.Index(i, j, k);
        const double* c1 = xk + kVars * fk.Index(i, j, k + 1);
        double* out = res + kVars * block_.Cell(i, j, k);
        for (int m = 0; m < kVars; ++m) {
          out[m] = (a1[m] - a0[m]) + (b1[m] - b0[m]) + (c1[m] - c0[m]);
        }
      }
    }
  }
  if (looping_) AddLoopingFlightSource(block_, w_, *looping_, r);
  if (source_) source_(block_, r);
}

}  // namespace dynderiv::flow
