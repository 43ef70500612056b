#include "solver/grid/grid_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "absl/strings/str_format.h"

namespace dynderiv::grid {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// 90° minus the angle between the face normal and `joint`.
double Orthogonality(const Eigen::Vector3d& area,
                     const Eigen::Vector3d& joint) {
  const double norm = area.norm() * joint.norm();
  if (norm == 0.0) return 90.0;
  const double c = std::clamp(std::abs(area.dot(joint)) / norm, 0.0, 1.0);
  return 90.0 - std::acos(c) * kRadToDeg;
}

class BlockAssessor {
 public:
  BlockAssessor(const BlockMetrics& m, int block, GridQuality* q)
      : m_(m), block_(block), q_(q) {}

  void Run() {
    extent_.assign(3, std::vector<double>(static_cast<size_t>(m_.CellCount())));
    for (int k = 0; k < m_.ck; ++k) {
      for (int j = 0; j < m_.cj; ++j) {
        for (int i = 0; i < m_.ci; ++i) CellChecks(i, j, k);
      }
    }
    for (int k = 0; k < m_.ck; ++k) {
      for (int j = 0; j < m_.cj; ++j) {
        for (int i = 0; i < m_.ci; ++i) NeighbourChecks(i, j, k);
      }
    }
    FaceChecks();
  }

 private:
  void CellChecks(int i, int j, int k) {
    const int64_t c = m_.Cell(i, j, k);
    const double v = m_.volume[c];
    q_->total_volume += v;
    if (q_->cells == 0 || v < q_->min_volume) {
      q_->min_volume = v;
      q_->min_volume_block = block_;
      q_->min_volume_cell = {i, j, k};
    }
    if (q_->cells == 0 || v > q_->max_volume) q_->max_volume = v;
    ++q_->cells;
    if (!(v > 0.0)) ++q_->non_positive_volumes;

    const Eigen::Vector3d* lo[3] = {&m_.i_face_area[m_.IFace(i, j, k)],
                                    &m_.j_face_area[m_.JFace(i, j, k)],
                                    &m_.k_face_area[m_.KFace(i, j, k)]};
    const Eigen::Vector3d* hi[3] = {&m_.i_face_area[m_.IFace(i + 1, j, k)],
                                    &m_.j_face_area[m_.JFace(i, j + 1, k)],
                                    &m_.k_face_area[m_.KFace(i, j, k + 1)]};
    double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
    double total_area = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double mean = 0.5 * (*lo[d] + *hi[d]).norm();
      const double h = mean > 0.0 ? std::abs(v) / mean : 0.0;
      extent_[d][c] = h;
      if (cells_along_[d] > 1) {
        smallest = std::min(smallest, h);
        largest = std::max(largest, h);
      }
      total_area += lo[d]->norm() + hi[d]->norm();
    }
    if (smallest > 0.0) {
      q_->max_aspect_ratio = std::max(q_->max_aspect_ratio, largest / smallest);
    }
    if (total_area > 0.0) {
      q_->max_closure_error = std::max(
          q_->max_closure_error, m_.ClosureError(i, j, k).norm() / total_area);
    }
  }

  void NeighbourChecks(int i, int j, int k) {
    const int64_t c = m_.Cell(i, j, k);
    const int next[3] = {i + 1 < m_.ci ? 1 : 0, j + 1 < m_.cj ? 1 : 0,
                         k + 1 < m_.ck ? 1 : 0};
    const int64_t neighbour[3] = {next[0] ? m_.Cell(i + 1, j, k) : -1,
                                  next[1] ? m_.Cell(i, j + 1, k) : -1,
                                  next[2] ? m_.Cell(i, j, k + 1) : -1};
    for (int d = 0; d < 3; ++d) {
      if (neighbour[d] < 0) continue;
      const double a = extent_[d][c], b = extent_[d][neighbour[d]];
      if (a > 0.0 && b > 0.0) {
        q_->max_growth_ratio =
            std::max(q_->max_growth_ratio, std::max(a / b, b / a));
      }
    }
  }

  // One face set: `left`/`right` give the cells on either side, or -1 on the
  // boundary (then the face centre stands in for the missing cell centre).
  template <typename CellsOf>
  void Faces(const std::vector<Eigen::Vector3d>& area,
             const std::vector<Eigen::Vector3d>& centre, int ni, int nj, int nk,
             CellsOf cells_of) {
    for (int k = 0; k < nk; ++k) {
      for (int j = 0; j < nj; ++j) {
        for (int i = 0; i < ni; ++i) {
          const int64_t f = i + int64_t{ni} * (j + int64_t{nj} * k);
          if (area[f].x() == 0.0 && area[f].y() == 0.0 && area[f].z() == 0.0) {
            ++q_->degenerate_faces;
            continue;
          }
          const auto [left, right] = cells_of(i, j, k);
          const Eigen::Vector3d a =
              left >= 0 ? m_.cell_centre[left] : centre[f];
          const Eigen::Vector3d b =
              right >= 0 ? m_.cell_centre[right] : centre[f];
          q_->min_orthogonality_deg = std::min(q_->min_orthogonality_deg,
                                               Orthogonality(area[f], b - a));
        }
      }
    }
  }

  void FaceChecks() {
    const auto cell_or_none = [&](int i, int j, int k) -> int64_t {
      if (i < 0 || j < 0 || k < 0 || i >= m_.ci || j >= m_.cj || k >= m_.ck) {
        return -1;
      }
      return m_.Cell(i, j, k);
    };
    Faces(m_.i_face_area, m_.i_face_centre, m_.ci + 1, m_.cj, m_.ck,
          [&](int i, int j, int k) {
            return std::pair{cell_or_none(i - 1, j, k), cell_or_none(i, j, k)};
          });
    Faces(m_.j_face_area, m_.j_face_centre, m_.ci, m_.cj + 1, m_.ck,
          [&](int i, int j, int k) {
            return std::pair{cell_or_none(i, j - 1, k), cell_or_none(i, j, k)};
          });
    Faces(m_.k_face_area, m_.k_face_centre, m_.ci, m_.cj, m_.ck + 1,
          [&](int i, int j, int k) {
            return std::pair{cell_or_none(i, j, k - 1), cell_or_none(i, j, k)};
          });
  }

  const BlockMetrics& m_;
  const int cells_along_[3] = {m_.ci, m_.cj, m_.ck};
  int block_;
  GridQuality* q_;
  std::vector<std::vector<double>> extent_;
};

}  // namespace

GridQuality AssessQuality(const StructuredGrid& grid,
                          const std::vector<BlockMetrics>& metrics) {
  GridQuality quality;
  for (size_t b = 0; b < grid.blocks.size(); ++b) {
    BlockAssessor(metrics[b], static_cast<int>(b), &quality).Run();
  }
  return quality;
}

absl::Status CheckPositiveVolumes(const GridQuality& quality) {
  if (quality.non_positive_volumes == 0) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrFormat(
      "%d of %d cells have a volume <= 0 (smallest %g in block %d at cell "
      "i=%d j=%d k=%d): the block is left-handed, folded or collapsed",
      quality.non_positive_volumes, quality.cells, quality.min_volume,
      quality.min_volume_block, quality.min_volume_cell[0],
      quality.min_volume_cell[1], quality.min_volume_cell[2]));
}

}  // namespace dynderiv::grid
