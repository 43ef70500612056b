#include "tests/support/synthetic_history.h"

#include <cmath>
#include <numbers>
#include <random>

namespace dynderiv::testing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<double> SampleTimes(double duration, int n, double jitter,
                                std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const double dt = duration / n;
  std::vector<double> t(n + 1);
  for (int j = 0; j <= n; ++j) {
    t[j] = j * dt + ((j > 0 && j < n) ? jitter * dt * u(rng) : 0.0);
  }
  return t;
}

}  // namespace

ident::TimeHistory MakeForcedHistory(const ForcedSignal& s) {
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double period = 2.0 * std::numbers::pi / s.k;
  const std::vector<double> t = SampleTimes(
      s.cycles * period, s.cycles * s.samples_per_cycle, s.jitter, rng);
  const double xm = s.amplitude_deg * kDeg;
  const double x0 = s.mean_deg * kDeg;
  const bool flap = s.motion == ident::ForcedMotion::kFlap;
  // Fundamental amplitude of each response: |static + i·k·rate|·xm.
  const double cm_static = flap ? 0.0 : s.cm_static;
  const double cn_static = flap ? 0.0 : s.cn_static;
  const double cm_amp = xm * std::hypot(cm_static, s.k * s.cm_rate);
  const double cn_amp = xm * std::hypot(cn_static, s.k * s.cn_rate);

  std::vector<double> alpha, theta, q, cm, cn;
  for (double ti : t) {
    const double dx = xm * std::sin(s.k * ti);
    const double rate = xm * s.k * std::cos(s.k * ti);
    const double x = x0 + dx;
    switch (s.motion) {
      case ident::ForcedMotion::kPitch:
        alpha.push_back(x / kDeg);
        theta.push_back(x / kDeg);
        q.push_back(rate);
        break;
      case ident::ForcedMotion::kPlunge:
        alpha.push_back(x / kDeg);
        theta.push_back(0.0);
        q.push_back(0.0);
        break;
      case ident::ForcedMotion::kFlap:
        alpha.push_back(0.0);
        theta.push_back(x / kDeg);
        q.push_back(rate);
        break;
    }
    const double extra_shape =
        s.second_harmonic * std::sin(2.0 * s.k * ti + 0.3) +
        s.transient * std::exp(-ti / (s.transient_cycles * period)) *
            std::cos(1.7 * s.k * ti);
    cm.push_back(s.cm0 + cm_static * dx + s.cm_rate * rate +
                 cm_amp * (extra_shape + s.noise * gauss(rng)));
    cn.push_back(s.cn0 + cn_static * dx + s.cn_rate * rate +
                 cn_amp * (extra_shape + s.noise * gauss(rng)));
  }
  return ident::TimeHistory(t, {{"alpha_deg", alpha},
                                {"theta_deg", theta},
                                {"q", q},
                                {"Cm", cm},
                                {"CN", cn},
                                {"CA", std::vector<double>(t.size(), 0.3)}});
}

const ident::IdentifiedDerivative* FindDerivative(
    const ident::IdentificationResult& result, const std::string& name,
    const std::string& method) {
  for (const auto& d : result.derivatives) {
    if (d.name == name && d.method == method) return &d;
  }
  return nullptr;
}

double CriticalCmAlpha(const FreeSignal& s) {
  const double a1 = (s.cm_damping - s.damping) / s.inertia;
  return -s.inertia * a1 * a1 / 4.0;
}

ident::TimeHistory MakeFreeHistory(const FreeSignal& s) {
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const std::vector<double> t =
      SampleTimes(s.duration, s.samples, s.jitter, rng);
  const double a1 = (s.cm_damping - s.damping) / s.inertia;
  const double a2 = s.cm_alpha / s.inertia;
  const double a3 = s.cm0 / s.inertia;
  const double eq = -a3 / a2;
  const double y0 = s.theta0_deg * kDeg - eq;
  const double v0 = s.rate0;
  const double d = a1 * a1 + 4.0 * a2;
  const bool critical = std::abs(d) <= 1e-12 * (a1 * a1 + 4 * std::abs(a2));

  std::vector<double> theta, q, cm;
  for (double ti : t) {
    double y = 0.0, v = 0.0;
    if (critical) {
      const double s1 = 0.5 * a1;
      const double b = v0 - s1 * y0;
      y = (y0 + b * ti) * std::exp(s1 * ti);
      v = (b + s1 * (y0 + b * ti)) * std::exp(s1 * ti);
    } else if (d < 0.0) {
      const double lambda = 0.5 * a1, nu = 0.5 * std::sqrt(-d);
      const double b = (v0 - lambda * y0) / nu;
      const double e = std::exp(lambda * ti);
      const double c = std::cos(nu * ti), sn = std::sin(nu * ti);
      y = e * (y0 * c + b * sn);
      v = e * (lambda * (y0 * c + b * sn) + nu * (-y0 * sn + b * c));
    } else {
      const double s1 = 0.5 * (a1 + std::sqrt(d)),
                   s2 = 0.5 * (a1 - std::sqrt(d));
      const double A = (v0 - s2 * y0) / (s1 - s2), B = y0 - A;
      y = A * std::exp(s1 * ti) + B * std::exp(s2 * ti);
      v = A * s1 * std::exp(s1 * ti) + B * s2 * std::exp(s2 * ti);
    }
    const double th = eq + y;
    theta.push_back((th + s.noise * std::abs(y0) * gauss(rng)) / kDeg);
    q.push_back(v);
    cm.push_back(s.cm0 + s.cm_alpha * th + s.cm_damping * v);
  }
  return ident::TimeHistory(
      t, {{"theta_deg", theta}, {"alpha_deg", theta}, {"q", q}, {"Cm", cm}});
}

}  // namespace dynderiv::testing
