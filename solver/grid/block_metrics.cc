#include "solver/grid/block_metrics.h"

#include <Eigen/Geometry>

namespace dynderiv::grid {
namespace {

// Vector area and centre of the face a-b-c-d (nodes in cyclic order): half
// the cross product of the diagonals (c − a) and (d − b).
void Face(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
          const Eigen::Vector3d& c, const Eigen::Vector3d& d,
          Eigen::Vector3d* area, Eigen::Vector3d* centre) {
  *area = 0.5 * (c - a).cross(d - b);
  *centre = 0.25 * (a + b + c + d);
}

}  // namespace

Eigen::Vector3d BlockMetrics::ClosureError(int i, int j, int k) const {
  return i_face_area[IFace(i + 1, j, k)] - i_face_area[IFace(i, j, k)] +
         j_face_area[JFace(i, j + 1, k)] - j_face_area[JFace(i, j, k)] +
         k_face_area[KFace(i, j, k + 1)] - k_face_area[KFace(i, j, k)];
}

BlockMetrics ComputeMetrics(const StructuredBlock& block) {
  BlockMetrics m;
  m.ci = block.ni() - 1;
  m.cj = block.nj() - 1;
  m.ck = block.nk() - 1;
  const auto p = [&](int i, int j, int k) { return block.Point(i, j, k); };

  m.i_face_area.resize(static_cast<size_t>(int64_t{m.ci + 1} * m.cj * m.ck));
  m.i_face_centre.resize(m.i_face_area.size());
  for (int k = 0; k < m.ck; ++k) {
    for (int j = 0; j < m.cj; ++j) {
      for (int i = 0; i <= m.ci; ++i) {
        const int64_t f = m.IFace(i, j, k);
        // Cyclic order j → k gives a vector along +i.
        Face(p(i, j, k), p(i, j + 1, k), p(i, j + 1, k + 1), p(i, j, k + 1),
             &m.i_face_area[f], &m.i_face_centre[f]);
      }
    }
  }
  m.j_face_area.resize(static_cast<size_t>(int64_t{m.ci} * (m.cj + 1) * m.ck));
  m.j_face_centre.resize(m.j_face_area.size());
  for (int k = 0; k < m.ck; ++k) {
    for (int j = 0; j <= m.cj; ++j) {
      for (int i = 0; i < m.ci; ++i) {
        const int64_t f = m.JFace(i, j, k);
        // Cyclic order k → i gives a vector along +j.
        Face(p(i, j, k), p(i, j, k + 1), p(i + 1, j, k + 1), p(i + 1, j, k),
             &m.j_face_area[f], &m.j_face_centre[f]);
      }
    }
  }
  m.k_face_area.resize(static_cast<size_t>(int64_t{m.ci} * m.cj * (m.ck + 1)));
  m.k_face_centre.resize(m.k_face_area.size());
  for (int k = 0; k <= m.ck; ++k) {
    for (int j = 0; j < m.cj; ++j) {
      for (int i = 0; i < m.ci; ++i) {
        const int64_t f = m.KFace(i, j, k);
        // Cyclic order i → j gives a vector along +k.
        Face(p(i, j, k), p(i + 1, j, k), p(i + 1, j + 1, k), p(i, j + 1, k),
             &m.k_face_area[f], &m.k_face_centre[f]);
      }
    }
  }

  m.volume.resize(static_cast<size_t>(m.CellCount()));
  m.cell_centre.resize(m.volume.size());
  for (int k = 0; k < m.ck; ++k) {
    for (int j = 0; j < m.cj; ++j) {
      for (int i = 0; i < m.ci; ++i) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int c = 0; c < 8; ++c) {
          centre += p(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        }
        centre /= 8.0;
        // Face centres relative to the cell centre keep the sum free of the
        // cancellation that absolute coordinates far from the origin cause.
        const auto flux = [&](const Eigen::Vector3d& area,
                              const Eigen::Vector3d& face_centre) {
          return area.dot(face_centre - centre);
        };
        const double volume = flux(m.i_face_area[m.IFace(i + 1, j, k)],
                                   m.i_face_centre[m.IFace(i + 1, j, k)]) -
                              flux(m.i_face_area[m.IFace(i, j, k)],
                                   m.i_face_centre[m.IFace(i, j, k)]) +
                              flux(m.j_face_area[m.JFace(i, j + 1, k)],
                                   m.j_face_centre[m.JFace(i, j + 1, k)]) -
                              flux(m.j_face_area[m.JFace(i, j, k)],
                                   m.j_face_centre[m.JFace(i, j, k)]) +
                              flux(m.k_face_area[m.KFace(i, j, k + 1)],
                                   m.k_face_centre[m.KFace(i, j, k + 1)]) -
                              flux(m.k_face_area[m.KFace(i, j, k)],
                                   m.k_face_centre[m.KFace(i, j, k)]);
        const int64_t c = m.Cell(i, j, k);
        m.volume[c] = volume / 3.0;
        m.cell_centre[c] = centre;
      }
    }
  }
  return m;
}

}  // namespace dynderiv::grid
