#ifndef DYNDERIV_SOLVER_TIME_CAUCHY_TEST_H_
#define DYNDERIV_SOLVER_TIME_CAUCHY_TEST_H_

#include <deque>
#include <vector>

namespace dynderiv::time {

// A Cauchy test on outputs of an iteration (the loads over the inner
// iterations of one physical step): settled once every output has changed by
// at most `tolerance`·scale over the last `window` iterations, or, where its
// last two changes each shrank by half or more (a Newton iteration's), once
// its distance to the limit estimated from that rate is as small. SU2 stops its
// inner iterations on the same kind of test of its force coefficients
// (INNER_ITER with CONV_CAUCHY_ELEMS / CONV_CAUCHY_EPS); here the scale is
// the caller's (the amplitude of the output's oscillation), so the tolerance
// is a fraction of the signal the identification reads.
class CauchyTest {
 public:
  // REQUIRES: window >= 1, tolerance >= 0.
  CauchyTest(int window, double tolerance);

  // Starts over (a new physical step). An output whose scale is not > 0 is
  // not tested (its amplitude is not known yet).
  void Begin(std::vector<double> scales);

  // Records the outputs of one iteration (one value per scale) and returns
  // whether the test is met. Not met until `window` + 1 values are in, or
  // 4 for an output converging at a rate of 1/2 or better.
  bool Add(const std::vector<double>& values);

  // max over the tested outputs of |change over the window| / scale after
  // the last Add (over the values so far until the window has filled), or
  // of the estimated distance to the limit where that is smaller;
  // 0 when nothing is tested, infinity for a NaN output.
  double relative_change() const { return relative_change_; }

 private:
  int window_;
  double tolerance_;
  std::vector<double> scales_;
  std::deque<std::vector<double>> recent_;
  double relative_change_ = 0.0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_CAUCHY_TEST_H_
