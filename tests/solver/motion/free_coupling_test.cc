// The Aitken-relaxed strong coupling against the exact fixed point of one
// implicit step: with a linear moment model in place of the flow, the
// BDF2 level for a given moment is linear in the moment, so the coupled
// state the iteration should reach is known in closed form.
#include "solver/motion/free_coupling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::motion {
namespace {

struct LinearMoment {
  double cm_alpha;
  double cm_damping;
  double operator()(const MotionState& s) const {
    return cm_alpha * s.theta + cm_damping * s.theta_rate;
  }
};

// The state that satisfies Trial(cm) = s with cm = moment(s), found from
// two probes of the (linear) trial map on a copy of the oscillator.
MotionState ExactCoupledState(FreePitchOscillator oscillator, double dt,
                              const LinearMoment& moment) {
  oscillator.BeginStep(dt);
  const MotionState a = oscillator.Trial(0.0);
  const MotionState b = oscillator.Trial(1.0);
  // moment(a + cm·(b − a)) = cm, both sides linear in cm.
  const double m0 = moment(a);
  const double slope = moment(b) - m0;
  const double cm = m0 / (1.0 - slope);
  return oscillator.Trial(cm);
}

struct Outcome {
  MotionState state;
  int updates = 0;
  bool settled = false;
};

Outcome Couple(FreePitchOscillator& oscillator, double dt,
               const LinearMoment& moment, int max_updates) {
  FreeCoupling coupling(oscillator);
  coupling.Begin(dt);
  Outcome out;
  while (out.updates < max_updates && !out.settled) {
    out.settled = coupling.Update(moment(coupling.state()));
    ++out.updates;
  }
  out.state = coupling.state();
  return out;
}

FreePitchOscillator Released(double inertia, const LinearMoment& moment) {
  FreePitchOscillator oscillator(inertia, 0.1, 0.05, 0.0);
  oscillator.SetInitialMoment(moment(oscillator.Current()));
  return oscillator;
}

TEST(FreeCouplingTest, ReachesTheImplicitStepOfAHeavyStructure) {
  const LinearMoment moment{-0.8, -2.0};
  FreePitchOscillator oscillator = Released(20.0, moment);
  const MotionState exact = ExactCoupledState(oscillator, 0.5, moment);
  const double increment = std::abs(exact.theta - 0.05);
  ASSERT_GT(increment, 0.0);
  const Outcome out = Couple(oscillator, 0.5, moment, 100);
  EXPECT_TRUE(out.settled);
  EXPECT_LT(out.updates, 20);
  EXPECT_NEAR(out.state.theta, exact.theta, 1e-3 * increment);
  EXPECT_NEAR(out.state.theta_rate, exact.theta_rate,
              1e-3 * std::abs(exact.theta_rate));
}

// A light structure with a stiff moment: the plain fixed-point iteration
// (moment handed over unrelaxed) diverges, since one trial's sensitivity
// to the moment times the moment's to θ exceeds one. The Aitken factor
// must bring it to the exact coupled state.
TEST(FreeCouplingTest, AitkenRelaxationTamesALightStructure) {
  const LinearMoment moment{-40.0, -5.0};
  const double inertia = 0.5, dt = 0.5;
  FreePitchOscillator probe = Released(inertia, moment);
  probe.BeginStep(dt);
  const double sensitivity =
      std::abs(moment(probe.Trial(1.0)) - moment(probe.Trial(0.0)));
  ASSERT_GT(sensitivity, 1.0) << "the plain iteration would converge";

  FreePitchOscillator oscillator = Released(inertia, moment);
  const MotionState exact = ExactCoupledState(oscillator, dt, moment);
  const Outcome out = Couple(oscillator, dt, moment, 200);
  EXPECT_TRUE(out.settled);
  EXPECT_NEAR(out.state.theta, exact.theta,
              1e-3 * std::abs(exact.theta - 0.05));
}

// Each step starts its relaxation afresh: two steps coupled one after the
// other give what two separately exact implicit steps give.
TEST(FreeCouplingTest, ConsecutiveStepsFollowTheExactSteps) {
  const LinearMoment moment{-0.8, -2.0};
  FreePitchOscillator coupled = Released(20.0, moment);
  FreePitchOscillator exact = Released(20.0, moment);
  for (int step = 0; step < 5; ++step) {
    const MotionState want = ExactCoupledState(exact, 0.5, moment);
    exact.BeginStep(0.5);
    exact.Trial(moment(want));
    exact.Accept();
    const Outcome out = Couple(coupled, 0.5, moment, 100);
    ASSERT_TRUE(out.settled) << "step " << step;
    coupled.Accept();
    EXPECT_NEAR(coupled.Current().theta, exact.Current().theta, 1e-6)
        << "step " << step;
  }
}

}  // namespace
}  // namespace dynderiv::motion
