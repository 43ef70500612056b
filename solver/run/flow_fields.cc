#include "solver/run/flow_fields.h"

#include <cmath>

namespace dynderiv::run {

FlowFields CellFields(const flow::FlowBlock& block,
                      const flow::ResidualEvaluator& residual,
                      const std::vector<double>& u) {
  FlowFields f;
  const bool turbulent = residual.turbulence() != nullptr;
  const double* nu = u.data() + flow::kVars * block.StoredCells();
  const std::vector<double>& w = residual.primitive();
  const double gamma = residual.gas().gamma;
  const double p_inf = residual.freestream()[4];
  for (int k = 0; k < block.ck(); ++k) {
    for (int j = 0; j < block.cj(); ++j) {
      for (int i = 0; i < block.ci(); ++i) {
        const double* p = w.data() + flow::kVars * block.Cell(i, j, k);
        f.density.push_back(p[0]);
        f.velocity.insert(f.velocity.end(), {p[1], p[2], p[3]});
        f.pressure.push_back(p[4]);
        const double speed = std::sqrt(p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
        f.mach.push_back(speed / std::sqrt(gamma * p[4] / p[0]));
        f.cp.push_back(2.0 * (p[4] - p_inf));
        if (turbulent) {
          const double nu_tilde = nu[block.Cell(i, j, k)];
          const double mu = residual.viscous()->model().Viscosity(p[4] / p[0]);
          f.nu_tilde.push_back(nu_tilde);
          f.eddy_viscosity_ratio.push_back(
              flow::SpalartAllmaras::EddyViscosity(p[0], mu, nu_tilde) / mu);
        }
      }
    }
  }
  return f;
}

std::vector<FlowFields> CellFields(const flow::MultiBlockFlow& flow,
                                   const std::vector<double>& u) {
  if (flow.size() == 1) {
    return {CellFields(flow.block(0), flow.residual(0), u)};
  }
  std::vector<FlowFields> fields;
  std::vector<double> part;
  for (int b = 0; b < flow.size(); ++b) {
    flow.Unpack(u, b, part);
    fields.push_back(CellFields(flow.block(b), flow.residual(b), part));
  }
  return fields;
}

std::vector<std::vector<grid::CellField>> VtkCellFields(
    const std::vector<FlowFields>& fields) {
  std::vector<std::vector<grid::CellField>> out;
  for (const FlowFields& f : fields) out.push_back(VtkCellFields(f));
  return out;
}

std::vector<grid::CellField> VtkCellFields(const FlowFields& f) {
  std::vector<grid::CellField> fields = {{"density", 1, f.density},
                                         {"velocity", 3, f.velocity},
                                         {"pressure", 1, f.pressure},
                                         {"mach", 1, f.mach},
                                         {"cp", 1, f.cp}};
  if (!f.nu_tilde.empty()) {
    fields.push_back({"nu_tilde", 1, f.nu_tilde});
    fields.push_back({"eddy_viscosity_ratio", 1, f.eddy_viscosity_ratio});
  }
  return fields;
}

grid::StructuredBlock MovedBlock(const grid::StructuredBlock& reference,
                                 const flow::RigidPose& pose,
                                 const Eigen::Vector3d& pivot_reference,
                                 double length) {
  grid::StructuredBlock moved = reference;
  const Eigen::Vector3d pivot0 = pivot_reference * length;
  const Eigen::Vector3d pivot = pose.pivot * length;
  for (int k = 0; k < reference.nk(); ++k) {
    for (int j = 0; j < reference.nj(); ++j) {
      for (int i = 0; i < reference.ni(); ++i) {
        moved.SetPoint(
            i, j, k,
            pivot + pose.rotation * (reference.Point(i, j, k) - pivot0));
      }
    }
  }
  return moved;
}

std::vector<grid::StructuredBlock> MovedBlocks(
    const std::vector<grid::StructuredBlock>& reference,
    const flow::RigidPose& pose, const Eigen::Vector3d& pivot_reference,
    double length) {
  std::vector<grid::StructuredBlock> moved;
  for (const grid::StructuredBlock& b : reference) {
    moved.push_back(MovedBlock(b, pose, pivot_reference, length));
  }
  return moved;
}

}  // namespace dynderiv::run
