#include "solver/grid/elliptic_smoothing.h"

#include <vector>

#include "solver/numerics/cubic_spline.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
namespace {

// Places the points of k-line i at the given distances along the spline
// through its current points (chord-length parametrized).
void Repopulate(int i, const std::vector<double>& fractions_or_distances,
                bool as_fractions, Mesh2d* mesh) {
  std::vector<double> s = {0.0}, x, y;
  for (int k = 0; k < mesh->nk; ++k) {
    x.push_back(mesh->at(i, k).x());
    y.push_back(mesh->at(i, k).y());
    if (k > 0) {
      s.push_back(s.back() + (mesh->at(i, k) - mesh->at(i, k - 1)).norm());
    }
  }
  const numerics::CubicSpline sx(s, x), sy(s, y);
  const double total = s.back();
  for (int k = 1; k + 1 < mesh->nk; ++k) {
    const double target = as_fractions ? fractions_or_distances[k] * total
                                       : fractions_or_distances[k];
    mesh->at(i, k) = {sx(target), sy(target)};
  }
}

double LineLength(const Mesh2d& mesh, int i) {
  double length = 0.0;
  for (int k = 1; k < mesh.nk; ++k) {
    length += (mesh.at(i, k) - mesh.at(i, k - 1)).norm();
  }
  return length;
}

void WinslowSweep(bool periodic_i, Mesh2d* mesh) {
  const int ni = mesh->ni, nk = mesh->nk;
  const int i_begin = periodic_i ? 0 : 1;
  const int i_end = ni - 1;  // exclusive: the last line is a boundary or seam
  for (int k = 1; k + 1 < nk; ++k) {
    for (int i = i_begin; i < i_end; ++i) {
      const int im = i > 0 ? i - 1 : ni - 2;  // periodic wrap past the seam
      const int ip = i + 1;
      const Eigen::Vector2d& e = mesh->at(ip, k);
      const Eigen::Vector2d& w = mesh->at(im, k);
      const Eigen::Vector2d& n = mesh->at(i, k + 1);
      const Eigen::Vector2d& s = mesh->at(i, k - 1);
      const Eigen::Vector2d x_xi = 0.5 * (e - w), x_eta = 0.5 * (n - s);
      const double alpha = x_eta.squaredNorm();
      const double beta = x_xi.dot(x_eta);
      const double gamma = x_xi.squaredNorm();
      const Eigen::Vector2d cross = mesh->at(ip, k + 1) - mesh->at(im, k + 1) -
                                    mesh->at(ip, k - 1) + mesh->at(im, k - 1);
      mesh->at(i, k) =
          (alpha * (e + w) + gamma * (n + s) - 0.5 * beta * cross) /
          (2.0 * (alpha + gamma));
      if (periodic_i && i == 0) mesh->at(ni - 1, k) = mesh->at(0, k);
    }
  }
}

}  // namespace

absl::Status SmoothMesh(int sweeps, const WallClustering& clustering,
                        bool periodic_i, Mesh2d* mesh) {
  std::vector<double> uniform(mesh->nk);
  for (int k = 0; k < mesh->nk; ++k) {
    uniform[k] = static_cast<double>(k) / (mesh->nk - 1);
  }
  for (int i = 0; i < mesh->ni; ++i) Repopulate(i, uniform, true, mesh);
  for (int sweep = 0; sweep < sweeps; ++sweep) WinslowSweep(periodic_i, mesh);
  for (int i = 0; i < mesh->ni; ++i) {
    ASSIGN_OR_RETURN(auto distances,
                     GeometricDistribution(LineLength(*mesh, i), clustering));
    Repopulate(i, distances, false, mesh);
  }
  if (periodic_i) {
    for (int k = 0; k < mesh->nk; ++k)
      mesh->at(mesh->ni - 1, k) = mesh->at(0, k);
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::grid
