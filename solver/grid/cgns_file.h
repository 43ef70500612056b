#ifndef DYNDERIV_SOLVER_GRID_CGNS_FILE_H_
#define DYNDERIV_SOLVER_GRID_CGNS_FILE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/grid/structured_block.h"
#include "solver/grid/vtk_writer.h"

namespace dynderiv::grid {

// A structured multi-block grid read from a CGNS file (the CFD General
// Notation System's SIDS, through Debian's libcgns Mid-Level Library), with
// the names of its zones (block b is zone zones[b]) and what reading
// changed.
struct CgnsGrid {
  StructuredGrid grid;
  std::vector<std::string> zones;
  // e.g. "zone 'fin' was left-handed: its i direction is reversed".
  std::vector<std::string> notes;
};

// The first base's zones, in the order libcgns lists them (by name), as
// blocks:
// - coordinates read in double;
// - each BC_t given by a PointRange at vertices as a patch, of the kind its
//   BCType maps to, or its family's FamilyBC for FamilySpecified (walls of
//   every sort: wall; BCFarfield, BCInflow, BCInflowSubsonic, BCOutflow:
//   far_field; BCInflowSupersonic; BCOutflowSupersonic and BCExtrapolate:
//   supersonic_outflow; BCSymmetryPlane; BCDegenerateLine and
//   BCDegeneratePoint: axis; BCOutflowSubsonic and BCTunnelOutflow:
//   pressure_outlet);
// - each GridConnectivity1to1_t as an interface, once per pair, a periodic
//   one with its translation (taken from the nodes, the file's in single
//   precision confirming it).
// A zone's own connection between the whole of two opposite faces, index
// for index, becomes a pair of periodic patches (coupled in the implicit
// operator). A left-handed zone (negative volume) is made right-handed by
// reversing its i direction, said in `notes`. Face cells with neither a BC nor
// a connection are left for the caller's coverage check.
//
// INVALID_ARGUMENT naming the zone and the problem:
// - no base or no zones;
// - an unstructured or 2-D zone;
// - a non-finite coordinate;
// - a BC by point list or not at vertices;
// - a BC type with no boundary kind;
// - a connection to an unknown zone, or one whose nodes do not match;
// - two conditions on one face cell (connections that disagree among them).
// NOT_FOUND or DATA_LOSS for a missing or unreadable file; RESOURCE_EXHAUSTED
// above `max_points`.
absl::StatusOr<CgnsGrid> ReadCgnsGrid(const std::string& path,
                                      int64_t max_points);

// Writes `grid` as one base of structured zones "block_0", "block_1", …:
// - coordinates;
// - a BC_t per patch (PointRange at vertices; its BCType from its kind, and
//   the kind as its name);
// - each interface from both sides (GridConnectivity1to1_t; a periodic
//   patch pair as a periodic connection);
// - with `fields` (fields[b] block b's), a cell-centred FlowSolution per
//   zone, under CGNS's names where there is one (Density, VelocityX/Y/Z,
//   Pressure, Mach, CoefPressure, TurbulentSANuTilde).
// ParaView and Tecplot read it as it is.
absl::Status WriteCgnsGrid(const StructuredGrid& grid,
                           const std::vector<std::vector<CellField>>* fields,
                           const std::string& path);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_CGNS_FILE_H_
