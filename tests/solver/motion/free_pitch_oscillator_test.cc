// The structural integrator of free pitch vibration against the exact
// damped response of I*·θ'' + c*·θ' = Cmα·θ + Cd·θ' (a linear moment model
// in place of the flow, coupled by the same per-iteration Trial calls the
// runner makes): second order in time, and the identification of the
// response returns the model's derivatives.
#include "solver/motion/free_pitch_oscillator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "solver/ident/free_identification.h"

namespace dynderiv::motion {
namespace {

struct LinearMoment {
  double cm_alpha = -0.8;
  double cm_damping = -2.0;  // Cmq + Cmα̇ per L/V
  double operator()(const MotionState& s) const {
    return cm_alpha * s.theta + cm_damping * s.theta_rate;
  }
};

constexpr double kInertia = 20.0;
constexpr double kMechanicalDamping = 0.5;
constexpr double kTheta0 = 0.05;

// θ(t) of the exact solution: roots of I s² + (c − Cd) s − Cmα = 0.
double ExactTheta(const LinearMoment& m, double t) {
  const double b = (kMechanicalDamping - m.cm_damping) / kInertia;
  const double c = -m.cm_alpha / kInertia;
  const std::complex<double> disc =
      std::sqrt(std::complex<double>(b * b - 4 * c));
  const std::complex<double> s1 = (-b + disc) / 2.0, s2 = (-b - disc) / 2.0;
  // θ(0) = θ0, θ'(0) = 0.
  const std::complex<double> a1 = -s2 * kTheta0 / (s1 - s2);
  const std::complex<double> a2 = s1 * kTheta0 / (s1 - s2);
  return (a1 * std::exp(s1 * t) + a2 * std::exp(s2 * t)).real();
}

// Runs to t_end with the strongly coupled iteration; returns θ samples.
std::vector<double> Simulate(const LinearMoment& m, double dt, double t_end,
                             std::vector<double>* times = nullptr) {
  FreePitchOscillator osc(kInertia, kMechanicalDamping, kTheta0, 0.0);
  osc.SetInitialMoment(m(osc.Current()));
  std::vector<double> theta{kTheta0};
  if (times) times->assign(1, 0.0);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int n = 0; n < steps; ++n) {
    MotionState s = osc.BeginStep(dt);
    for (int it = 0; it < 50; ++it) {
      const MotionState next = osc.Trial(m(s));
      const bool done = std::abs(next.theta - s.theta) < 1e-16;
      s = next;
      if (done) break;
    }
    osc.Accept();
    theta.push_back(osc.Current().theta);
    if (times) times->push_back(osc.Current().t);
  }
  return theta;
}

TEST(FreePitchOscillatorTest, SecondOrderAgainstExactDampedResponse) {
  const LinearMoment m;
  const double t_end = 40.0;
  std::vector<double> errors;
  for (double dt : {0.2, 0.1, 0.05}) {
    const std::vector<double> theta = Simulate(m, dt, t_end);
    double e = 0.0;
    for (size_t n = 0; n < theta.size(); ++n) {
      e = std::max(e, std::abs(theta[n] - ExactTheta(m, n * dt)));
    }
    errors.push_back(e);
  }
  // The BDF1 start is a local O(Δt²) error, so the global order stays 2.
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.15);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 2.0, 0.1);
  EXPECT_LT(errors[2] / kTheta0, 2e-3);
}

TEST(FreePitchOscillatorTest, IdentificationRecoversTheMomentModel) {
  const LinearMoment m;
  std::vector<double> t;
  const std::vector<double> theta = Simulate(m, 0.02, 150.0, &t);
  std::vector<double> theta_deg(theta.size());
  for (size_t n = 0; n < theta.size(); ++n)
    theta_deg[n] = theta[n] * 180 / M_PI;
  ident::TimeHistory history(t, {{"theta_deg", theta_deg}});
  ident::FreeOptions options;
  options.inertia = kInertia;
  options.damping = kMechanicalDamping;
  options.methods = {"fit"};
  auto result = ident::IdentifyFree(history, options);
  ASSERT_TRUE(result.ok()) << result.status();
  for (const auto& d : result->derivatives) {
    const double expected = d.name == "Cm_alpha" ? m.cm_alpha : m.cm_damping;
    EXPECT_NEAR(d.value, expected, 0.01 * std::abs(expected)) << d.name;
  }
}

TEST(FreePitchOscillatorTest, RestoredLevelsContinueBitForBit) {
  const LinearMoment m;
  auto advance = [&](FreePitchOscillator& osc, int steps) {
    for (int n = 0; n < steps; ++n) {
      MotionState s = osc.BeginStep(0.1);
      for (int it = 0; it < 5; ++it) s = osc.Trial(m(s));
      osc.Accept();
    }
  };
  FreePitchOscillator whole(kInertia, kMechanicalDamping, kTheta0, 0.0);
  advance(whole, 40);
  FreePitchOscillator first(kInertia, kMechanicalDamping, kTheta0, 0.0);
  advance(first, 17);
  FreePitchOscillator resumed(kInertia, kMechanicalDamping, 0.0, 0.0);
  resumed.Restore(first.levels());
  advance(resumed, 23);
  EXPECT_EQ(resumed.Current().theta, whole.Current().theta);
  EXPECT_EQ(resumed.Current().theta_rate, whole.Current().theta_rate);
}

}  // namespace
}  // namespace dynderiv::motion
