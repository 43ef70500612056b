#include "solver/time/fgmres.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace dynderiv::time {
namespace {

constexpr int64_t kChunk = 8192;

// y += a·x.
void Axpy(double a, const std::vector<double>& x, std::vector<double>& y) {
  const int64_t n = static_cast<int64_t>(x.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (int64_t c = 0; c < n; c += kChunk) {
    const int64_t end = std::min(n, c + kChunk);
    for (int64_t i = c; i < end; ++i) y[i] += a * x[i];
  }
}

void Scale(double a, std::vector<double>& x) {
  const int64_t n = static_cast<int64_t>(x.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (int64_t c = 0; c < n; c += kChunk) {
    const int64_t end = std::min(n, c + kChunk);
    for (int64_t i = c; i < end; ++i) x[i] *= a;
  }
}

}  // namespace

double ChunkedDot(const std::vector<double>& x, const std::vector<double>& y) {
  const int64_t n = static_cast<int64_t>(x.size());
  const int64_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<double> partial(chunks, 0.0);
#pragma omp parallel for schedule(dynamic, 4)
  for (int64_t c = 0; c < chunks; ++c) {
    const int64_t end = std::min(n, (c + 1) * kChunk);
    double s = 0.0;
    for (int64_t i = c * kChunk; i < end; ++i) s += x[i] * y[i];
    partial[c] = s;
  }
  double sum = 0.0;
  for (double s : partial) sum += s;
  return sum;
}

Fgmres::Fgmres(int64_t n, int dimension) : n_(n), dimension_(dimension) {
  v_.assign(dimension + 1, std::vector<double>(n, 0.0));
  z_.assign(dimension, std::vector<double>(n, 0.0));
  w_.assign(n, 0.0);
}

KrylovReport Fgmres::Solve(const LinearMap& a, const LinearMap& preconditioner,
                           const std::vector<double>& b, double tolerance,
                           std::vector<double>& x) {
  KrylovReport report;
  x.assign(n_, 0.0);
  const double beta = std::sqrt(ChunkedDot(b, b));
  report.initial_norm = report.final_norm = beta;
  if (!(beta > 0.0)) return report;
  const int m = dimension_;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs(m), sn(m);
  g(0) = beta;
  v_[0] = b;
  Scale(1.0 / beta, v_[0]);
  int j = 0;
  while (j < m) {
    preconditioner(v_[j], z_[j]);
    a(z_[j], w_);
    for (int i = 0; i <= j; ++i) {
      h(i, j) = ChunkedDot(w_, v_[i]);
      Axpy(-h(i, j), v_[i], w_);
    }
    h(j + 1, j) = std::sqrt(ChunkedDot(w_, w_));
    // The earlier rotations on the new column, then the one that zeroes
    // its subdiagonal.
    for (int i = 0; i < j; ++i) {
      const double t = cs(i) * h(i, j) + sn(i) * h(i + 1, j);
      h(i + 1, j) = -sn(i) * h(i, j) + cs(i) * h(i + 1, j);
      h(i, j) = t;
    }
    const double r = std::hypot(h(j, j), h(j + 1, j));
    const double breakdown = h(j + 1, j);
    cs(j) = r > 0.0 ? h(j, j) / r : 1.0;
    sn(j) = r > 0.0 ? h(j + 1, j) / r : 0.0;
    h(j, j) = r;
    h(j + 1, j) = 0.0;
    g(j + 1) = -sn(j) * g(j);
    g(j) = cs(j) * g(j);
    ++j;
    report.final_norm = std::abs(g(j));
    // A zero subdiagonal: the Krylov space holds the solution.
    if (report.final_norm <= tolerance * beta || !(breakdown > 0.0)) break;
    v_[j] = w_;
    Scale(1.0 / breakdown, v_[j]);
  }
  report.iterations = j;
  // H(0:j, 0:j)·y = g(0:j), upper triangular after the rotations; a zero
  // pivot (an operator that maps a direction to nothing) keeps y = 0 there.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(j);
  for (int i = j - 1; i >= 0; --i) {
    double s = g(i);
    for (int c = i + 1; c < j; ++c) s -= h(i, c) * y(c);
    y(i) = h(i, i) != 0.0 ? s / h(i, i) : 0.0;
  }
  for (int i = 0; i < j; ++i) Axpy(y(i), z_[i], x);
  return report;
}

size_t Fgmres::MemoryBytes() const {
  return (v_.size() + z_.size() + 1) * size_t(n_) * sizeof(double);
}

}  // namespace dynderiv::time
