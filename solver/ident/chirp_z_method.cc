#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "solver/ident/chirp_z.h"
#include "solver/ident/forced_methods.h"
#include "solver/ident/motion_projection.h"
#include "solver/numerics/cubic_spline.h"

namespace dynderiv::ident {
namespace {

using numerics::CubicSpline;

constexpr double kHalfBand = 0.10;  // band = ω·(1 ± kHalfBand)
constexpr int kHalfBins = 40;       // the forcing frequency is bin kHalfBins

// The window resampled at N uniform points τ_j = a + j·Δτ, j < N (the
// periodic rectangle rule), by a cubic spline through the raw samples.
std::vector<std::complex<double>> Resample(const std::vector<double>& t,
                                           const std::vector<double>& f,
                                           double a, double dtau, int n) {
  const CubicSpline spline(t, f);
  std::vector<std::complex<double>> out(n);
  for (int j = 0; j < n; ++j) out[j] = spline(a + j * dtau);
  return out;
}

}  // namespace

absl::StatusOr<ForcedEstimate> ChirpZMethod(const ForcedProblem& problem,
                                            const std::string& response) {
  const int inside =
      static_cast<int>(problem.inside_end - problem.inside_begin);
  const int n = std::max(16 * problem.cycles, inside);
  const double a = problem.window_start;
  const double dtau = (problem.window_end - a) / n;
  const double omega0 = problem.omega * (1.0 - kHalfBand);
  const double d_omega = problem.omega * kHalfBand / kHalfBins;
  const int bins = 2 * kHalfBins + 1;

  // Spectra on the band of the response and of each regressor (the constant
  // regressor resamples to itself).
  const std::vector<double>* columns[] = {
      &problem.responses.at(response), &problem.dx_model, &problem.rate_model};
  std::vector<std::complex<double>> at_forcing(3);
  std::vector<double> response_magnitude;
  double means[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < 3; ++c) {
    const std::vector<std::complex<double>> samples =
        Resample(problem.t, *columns[c], a, dtau, n);
    for (const auto& s : samples) means[c] += s.real() * dtau;
    const std::vector<std::complex<double>> spectrum =
        ChirpZ(samples, bins, omega0, d_omega, dtau);
    at_forcing[c] = spectrum[kHalfBins] * dtau;
    if (c == 0) {
      for (const auto& s : spectrum) response_magnitude.push_back(std::abs(s));
    }
  }

  // Rows: the window integral, Re and Im of the transform at ω, each applied
  // to (1, Δx, ẋ) and to the response.
  const double length = n * dtau;
  Eigen::Matrix3d M;
  M << length, means[1], means[2],                      //
      0.0, at_forcing[1].real(), at_forcing[2].real(),  //
      0.0, at_forcing[1].imag(), at_forcing[2].imag();
  // The uniform ∑ e^{−iωτ_j} over whole cycles vanishes; computed, not
  // assumed, so a window that is not quite whole stays consistent.
  std::complex<double> ones_transform = 0.0;
  double cos2 = 0.0, sin2 = 0.0, cos_sin = 0.0, sum_cos = 0.0, sum_sin = 0.0;
  for (int j = 0; j < n; ++j) {
    const std::complex<double> e = std::polar(dtau, -problem.omega * j * dtau);
    ones_transform += e;
    cos2 += e.real() * e.real();
    sin2 += e.imag() * e.imag();
    cos_sin += e.real() * e.imag();
    sum_cos += e.real() * dtau;
    sum_sin += e.imag() * dtau;
  }
  M(1, 0) = ones_transform.real();
  M(2, 0) = ones_transform.imag();
  const Eigen::Vector3d b(means[0], at_forcing[0].real(), at_forcing[0].imag());
  Eigen::Matrix3d gram;
  gram << n * dtau * dtau, sum_cos, sum_sin,  //
      sum_cos, cos2, cos_sin,                 //
      sum_sin, cos_sin, sin2;
  absl::StatusOr<ProjectionEstimate> e =
      SolveProjectionSystem(M, b, gram, problem.noise_sigma.at(response));
  if (!e.ok()) return e.status();

  ForcedEstimate out = ToForcedEstimate(*e);

  const int peak = static_cast<int>(
      std::max_element(response_magnitude.begin(), response_magnitude.end()) -
      response_magnitude.begin());
  if (peak == 0 || peak == bins - 1) {
    out.warnings.push_back(absl::StrFormat(
        "czt: the %s spectrum grows toward the band edge (ω = %.4g) instead "
        "of peaking at the forcing frequency %.4g; the response may not be "
        "locked to the forcing",
        response, omega0 + peak * d_omega, problem.omega));
  }
  return out;
}

}  // namespace dynderiv::ident
