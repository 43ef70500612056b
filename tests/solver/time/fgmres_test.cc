// FGMRES against dense LU on small nonsymmetric systems: the exact solution
// in n iterations, the Arnoldi estimate of the residual equal to the true
// one, and one iteration with the exact inverse as preconditioner.
#include "solver/time/fgmres.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::time {
namespace {

struct System {
  explicit System(int n) : a(n, n), b(n) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = unit(random);
      a(i, i) += 2.0 * std::sqrt(double(n));  // nonsingular, nonsymmetric
      b_vector.push_back(unit(random));
      b(i) = b_vector.back();
    }
  }
  Fgmres::LinearMap Map(const Eigen::MatrixXd& m) const {
    return [&m](const std::vector<double>& in, std::vector<double>& out) {
      const Eigen::VectorXd y =
          m * Eigen::Map<const Eigen::VectorXd>(in.data(), in.size());
      out.assign(y.data(), y.data() + y.size());
    };
  }
  double TrueResidual(const std::vector<double>& x) const {
    return (b - a * Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()))
        .norm();
  }
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  std::vector<double> b_vector;
};

TEST(FgmresTest, FullDimensionSolvesExactly) {
  const int n = 40;
  System s(n);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Fgmres fgmres(n, n);
  std::vector<double> x;
  const KrylovReport r =
      fgmres.Solve(s.Map(s.a), s.Map(identity), s.b_vector, 1e-13, x);
  const Eigen::VectorXd direct = s.a.partialPivLu().solve(s.b);
  double error = 0.0;
  for (int i = 0; i < n; ++i)
    error = std::max(error, std::abs(x[i] - direct(i)));
  EXPECT_LT(error, 1e-11 * direct.cwiseAbs().maxCoeff());
  EXPECT_LE(r.iterations, n);
  EXPECT_NEAR(r.initial_norm, s.b.norm(), 1e-14 * s.b.norm());
}

TEST(FgmresTest, StopsAtTheToleranceWithTheTrueResidual) {
  const int n = 60;
  System s(n);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Fgmres fgmres(n, 30);
  std::vector<double> x;
  const KrylovReport r =
      fgmres.Solve(s.Map(s.a), s.Map(identity), s.b_vector, 1e-3, x);
  EXPECT_LT(r.iterations, 30);
  EXPECT_LE(r.final_norm, 1e-3 * r.initial_norm);
  // The least-squares estimate is the residual of the x returned.
  EXPECT_NEAR(s.TrueResidual(x), r.final_norm, 1e-10 * r.initial_norm);
  // One fewer iteration would not have met it (it stopped at the first).
  Fgmres shorter(n, r.iterations - 1);
  const KrylovReport early =
      shorter.Solve(s.Map(s.a), s.Map(identity), s.b_vector, 1e-3, x);
  EXPECT_GT(early.final_norm, 1e-3 * early.initial_norm);
}

TEST(FgmresTest, ExactInverseAsPreconditionerTakesOneIteration) {
  const int n = 30;
  System s(n);
  const Eigen::MatrixXd inverse = s.a.inverse();
  Fgmres fgmres(n, 10);
  std::vector<double> x;
  const KrylovReport r =
      fgmres.Solve(s.Map(s.a), s.Map(inverse), s.b_vector, 1e-10, x);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT(s.TrueResidual(x), 1e-10 * s.b.norm());
}

TEST(FgmresTest, ZeroRightHandSideGivesZero) {
  System s(5);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(5, 5);
  Fgmres fgmres(5, 3);
  std::vector<double> x(5, 1.0);
  const KrylovReport r = fgmres.Solve(s.Map(s.a), s.Map(identity),
                                      std::vector<double>(5, 0.0), 0.1, x);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(x, std::vector<double>(5, 0.0));
}

TEST(FgmresTest, DotProductIsTheSameForAnyNumberOfThreads) {
#ifdef _OPENMP
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> x(100'003), y(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    x[i] = unit(random);
    y[i] = unit(random) * 1e3;
  }
  std::vector<double> dots;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    dots.push_back(ChunkedDot(x, y));
  }
  omp_set_num_threads(1);
  EXPECT_EQ(dots[0], dots[1]);
  EXPECT_EQ(dots[0], dots[2]);
  EXPECT_NEAR(dots[0],
              Eigen::Map<Eigen::VectorXd>(x.data(), x.size())
                  .dot(Eigen::Map<Eigen::VectorXd>(y.data(), y.size())),
              1e-9 * std::abs(dots[0]) + 1e-6);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

}  // namespace
}  // namespace dynderiv::time
