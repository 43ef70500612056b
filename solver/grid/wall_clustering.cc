#include "solver/grid/wall_clustering.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace dynderiv::grid {
namespace {

// Length covered by n cells growing from h at ratio q: h·(qⁿ − 1)/(q − 1).
double Covered(double h, double q, int n) {
  if (q == 1.0) return h * n;
  return h * std::expm1(n * std::log(q)) / (q - 1.0);
}

}  // namespace

int CellsToReach(double length, double first_spacing, double growth) {
  return static_cast<int>(std::ceil(
      std::log1p(length * (growth - 1.0) / first_spacing) / std::log(growth)));
}

absl::StatusOr<std::vector<double>> GeometricDistribution(
    double length, const WallClustering& c) {
  const int n = c.cells;
  const double h = c.first_spacing;
  if (h * n >= length) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "grid.wall_spacing: a first spacing of %g is too large for %d cells "
        "on a wall-normal line of length %g (uniform spacing would be %g); "
        "use a smaller grid.wall_spacing or fewer grid.normal cells",
        h, n, length, length / n));
  }
  if (Covered(h, c.growth_limit, n) < length) {
    const int needed = CellsToReach(length, h, c.growth_limit);
    return absl::InvalidArgumentError(absl::StrFormat(
        "grid.normal = %d cells cannot span the wall-normal line of length %g "
        "from a first spacing of %g with growth <= grid.growth_limit = %g "
        "(%d cells reach only %g); use grid.normal >= %d, or a larger "
        "grid.wall_spacing or grid.growth_limit",
        n, length, h, c.growth_limit, n, Covered(h, c.growth_limit, n),
        needed));
  }
  // Covered() rises monotonically in q: bisection to round-off.
  double lo = 1.0, hi = c.growth_limit;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (Covered(h, mid, n) < length ? lo : hi) = mid;
  }
  const double q = 0.5 * (lo + hi);
  std::vector<double> s(static_cast<size_t>(n) + 1, 0.0);
  double spacing = h;
  for (int k = 1; k <= n; ++k) {
    s[k] = s[k - 1] + spacing;
    spacing *= q;
  }
  // Close exactly on the outer boundary; the residue is at round-off level.
  s[n] = length;
  return s;
}

}  // namespace dynderiv::grid
