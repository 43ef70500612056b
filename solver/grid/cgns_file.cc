#include "solver/grid/cgns_file.h"

#include <cgnslib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/grid/block_interface.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/block_split.h"

namespace dynderiv::grid {
namespace {

// Closes the file whatever way the reader leaves.
class CgnsFile {
 public:
  explicit CgnsFile(int fn) : fn_(fn) {}
  ~CgnsFile() {
    if (fn_ >= 0) cg_close(fn_);
  }
  CgnsFile(const CgnsFile&) = delete;
  CgnsFile& operator=(const CgnsFile&) = delete;
  int fn() const { return fn_; }
  // Closes it now (a writer must see the close succeed).
  int Close() {
    const int rc = cg_close(fn_);
    fn_ = -1;
    return rc;
  }

 private:
  int fn_;
};

absl::Status Failed(const std::string& path, const std::string& what) {
  return absl::DataLossError(
      absl::StrCat(path, ": ", what, ": ", cg_get_error()));
}

std::optional<BoundaryKind> KindOf(BCType_t type) {
  switch (type) {
    case BCWall:
    case BCWallInviscid:
    case BCWallViscous:
    case BCWallViscousHeatFlux:
    case BCWallViscousIsothermal:
      return BoundaryKind::kWall;
    case BCFarfield:
    case BCInflow:
    case BCInflowSubsonic:
    case BCOutflow:
      return BoundaryKind::kFarField;
    case BCInflowSupersonic:
      return BoundaryKind::kSupersonicInflow;
    case BCOutflowSupersonic:
    case BCExtrapolate:
      return BoundaryKind::kSupersonicOutflow;
    case BCSymmetryPlane:
      return BoundaryKind::kSymmetry;
    case BCDegenerateLine:
    case BCDegeneratePoint:
      return BoundaryKind::kAxis;
    case BCOutflowSubsonic:
    case BCTunnelOutflow:
      return BoundaryKind::kPressureOutlet;
    default:
      return std::nullopt;
  }
}

BCType_t TypeOf(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::kWall:
      return BCWall;
    case BoundaryKind::kFarField:
      return BCFarfield;
    case BoundaryKind::kSupersonicInflow:
      return BCInflowSupersonic;
    case BoundaryKind::kSupersonicOutflow:
      return BCOutflowSupersonic;
    case BoundaryKind::kSymmetry:
      return BCSymmetryPlane;
    case BoundaryKind::kAxis:
      return BCDegenerateLine;
    case BoundaryKind::kPressureOutlet:
      return BCOutflowSubsonic;
    case BoundaryKind::kPeriodic:
    case BoundaryKind::kInterface:
      break;
  }
  return BCTypeUserDefined;
}

// The FamilyBC of every family of base B, by family name.
std::map<std::string, BCType_t> FamilyTypes(int fn, int B) {
  std::map<std::string, BCType_t> types;
  int families = 0;
  if (cg_nfamilies(fn, B, &families) != CG_OK) return types;
  for (int F = 1; F <= families; ++F) {
    char name[33] = {0};
    int nboco = 0, ngeos = 0;
    if (cg_family_read(fn, B, F, name, &nboco, &ngeos) != CG_OK) continue;
    if (nboco < 1) continue;
    char bc_name[33] = {0};
    BCType_t type = BCTypeNull;
    if (cg_fambc_read(fn, B, F, 1, bc_name, &type) == CG_OK) {
      types[name] = type;
    }
  }
  return types;
}

struct ZoneHeader {
  std::string name;
  int ni = 0, nj = 0, nk = 0;
};

absl::Status ReadZoneCoordinates(int fn, int B, int Z, const ZoneHeader& h,
                                 StructuredBlock& block) {
  const cgsize_t rmin[3] = {1, 1, 1}, rmax[3] = {h.ni, h.nj, h.nk};
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  std::vector<double>* arrays[3] = {&block.x(), &block.y(), &block.z()};
  for (int c = 0; c < 3; ++c) {
    if (cg_coord_read(fn, B, Z, names[c], RealDouble, rmin, rmax,
                      arrays[c]->data()) != CG_OK) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "zone '%s': no %s (%s)", h.name, names[c], cg_get_error()));
    }
    const std::vector<double>& v = *arrays[c];
    for (size_t n = 0; n < v.size(); ++n) {
      if (std::isfinite(v[n])) continue;
      const int i = int(n % h.ni), j = int(n / h.ni % h.nj),
                k = int(n / (int64_t{h.ni} * h.nj));
      return absl::InvalidArgumentError(absl::StrFormat(
          "zone '%s': %s is %g at node (%d, %d, %d) (1-based); coordinates "
          "must be finite",
          h.name, names[c], v[n], i + 1, j + 1, k + 1));
    }
  }
  return absl::OkStatus();
}

absl::Status ReadZoneBoundaries(int fn, int B, int Z, int block,
                                const ZoneHeader& h,
                                const std::map<std::string, BCType_t>& families,
                                StructuredGrid& grid) {
  int bocos = 0;
  if (cg_nbocos(fn, B, Z, &bocos) != CG_OK) bocos = 0;
  for (int BC = 1; BC <= bocos; ++BC) {
    char name[33] = {0};
    BCType_t type = BCTypeNull;
    PointSetType_t set = PointSetTypeNull;
    cgsize_t points = 0, normal_size = 0;
    int normal_index[3] = {0, 0, 0}, datasets = 0;
    DataType_t normal_type = DataTypeNull;
    if (cg_boco_info(fn, B, Z, BC, name, &type, &set, &points, normal_index,
                     &normal_size, &normal_type, &datasets) != CG_OK) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "zone '%s': BC %d unreadable (%s)", h.name, BC, cg_get_error()));
    }
    const std::string where =
        absl::StrFormat("zone '%s' BC '%s'", h.name, name);
    if (set != PointRange || points != 2) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: given as %s; dynderiv reads BCs given by a PointRange of "
          "vertices",
          where, cg_PointSetTypeName(set)));
    }
    GridLocation_t location = Vertex;
    if (cg_boco_gridlocation_read(fn, B, Z, BC, &location) == CG_OK &&
        location != Vertex) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: its range is at %s; dynderiv reads BC ranges at Vertex", where,
          cg_GridLocationName(location)));
    }
    cgsize_t range[6] = {0, 0, 0, 0, 0, 0};
    if (cg_boco_read(fn, B, Z, BC, range, nullptr) != CG_OK) {
      return absl::InvalidArgumentError(
          absl::StrFormat("%s: range unreadable (%s)", where, cg_get_error()));
    }
    if (type == FamilySpecified) {
      char family[33] = {0};
      if (cg_goto(fn, B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end") ==
              CG_OK &&
          cg_famname_read(family) == CG_OK) {
        const auto it = families.find(family);
        if (it == families.end()) {
          return absl::InvalidArgumentError(absl::StrFormat(
              "%s: family '%s' has no FamilyBC to say what it is", where,
              family));
        }
        type = it->second;
      }
    }
    const std::optional<BoundaryKind> kind = KindOf(type);
    if (!kind) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: BCType %s has no dynderiv boundary kind (walls of every sort, "
          "BCFarfield, BCInflow, BCInflowSubsonic, BCOutflow, "
          "BCInflowSupersonic, BCOutflowSupersonic, BCExtrapolate, "
          "BCSymmetryPlane, BCDegenerateLine, BCDegeneratePoint, "
          "BCOutflowSubsonic, BCTunnelOutflow)",
          where, cg_BCTypeName(type)));
    }
    NodeBox box;
    for (int d = 0; d < 3; ++d) {
      box.lo[d] = int(std::min(range[d], range[d + 3])) - 1;
      box.hi[d] = int(std::max(range[d], range[d + 3])) - 1;
    }
    auto face = FaceOfBox(grid.blocks[block], box);
    if (!face.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": ", face.status().message()));
    }
    grid.patches.push_back(
        PatchOfBox(block, grid.blocks[block], *face, box, *kind));
  }
  return absl::OkStatus();
}

absl::Status ReadZoneConnections(int fn, int B, int Z, int block,
                                 const std::vector<ZoneHeader>& zones,
                                 StructuredGrid& grid) {
  int count = 0;
  if (cg_n1to1(fn, B, Z, &count) != CG_OK) count = 0;
  const std::string& zone = zones[block].name;
  for (int I = 1; I <= count; ++I) {
    char name[33] = {0}, donor_name[33] = {0};
    cgsize_t range[6], donor_range[6];
    int transform[3];
    if (cg_1to1_read(fn, B, Z, I, name, donor_name, range, donor_range,
                     transform) != CG_OK) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "zone '%s': connection %d unreadable (%s)", zone, I, cg_get_error()));
    }
    const std::string what =
        absl::StrFormat("zone '%s' connection '%s'", zone, name);
    const auto donor =
        std::find_if(zones.begin(), zones.end(),
                     [&](const ZoneHeader& z) { return z.name == donor_name; });
    if (donor == zones.end()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: its donor zone '%s' is not in the base", what, donor_name));
    }
    BlockInterface c;
    c.block = block;
    c.donor = int(donor - zones.begin());
    for (int d = 0; d < 3; ++d) {
      c.begin[d] = int(range[d]) - 1;
      c.end[d] = int(range[d + 3]) - 1;
      c.donor_begin[d] = int(donor_range[d]) - 1;
      c.donor_end[d] = int(donor_range[d + 3]) - 1;
      c.transform[d] = transform[d];
    }
    float centre[3], angle[3], translation[3];
    const bool periodic =
        cg_1to1_periodic_read(fn, B, Z, I, centre, angle, translation) == CG_OK;
    if (periodic) {
      if (angle[0] != 0.0f || angle[1] != 0.0f || angle[2] != 0.0f) {
        return absl::InvalidArgumentError(absl::StrCat(
            what,
            ": rotational periodicity is not supported (translation "
            "only)"));
      }
      // The nodes say it in double; the file's single precision confirms.
      const StructuredBlock& a = grid.blocks[c.block];
      const StructuredBlock& b = grid.blocks[c.donor];
      const NodeIndex p = c.begin, q = c.donor_begin;
      const bool inside = p[0] >= 0 && p[1] >= 0 && p[2] >= 0 &&
                          p[0] < a.ni() && p[1] < a.nj() && p[2] < a.nk() &&
                          q[0] >= 0 && q[1] >= 0 && q[2] >= 0 &&
                          q[0] < b.ni() && q[1] < b.nj() && q[2] < b.nk();
      if (inside) {
        c.translation = b.Point(q[0], q[1], q[2]) - a.Point(p[0], p[1], p[2]);
        const Eigen::Vector3d file(translation[0], translation[1],
                                   translation[2]);
        if ((c.translation - file).norm() > 1e-5 * std::max(1.0, file.norm())) {
          return absl::InvalidArgumentError(absl::StrFormat(
              "%s: its periodic translation (%g, %g, %g) is not the one "
              "between its nodes (%g, %g, %g)",
              what, file.x(), file.y(), file.z(), c.translation.x(),
              c.translation.y(), c.translation.z()));
        }
      }
    }
    if (absl::Status s = CheckInterface(grid, what, c); !s.ok()) return s;
    const bool known = std::any_of(
        grid.interfaces.begin(), grid.interfaces.end(),
        [&](const BlockInterface& o) { return o == c || o == Reversed(c); });
    if (!known) grid.interfaces.push_back(c);
  }
  return absl::OkStatus();
}

// The zones' names in messages about face cells.
absl::Status CheckNoOverlaps(const CgnsGrid& g) {
  const std::vector<std::vector<int>> cover = FaceCoverage(g.grid);
  for (size_t f = 0; f < cover.size(); ++f) {
    const auto it = std::find_if(cover[f].begin(), cover[f].end(),
                                 [](int c) { return c > 1; });
    if (it == cover[f].end()) continue;
    const int block = int(f / 6);
    const StructuredBlock& b = g.grid.blocks[block];
    const int cells[3] = {b.ni() - 1, b.nj() - 1, b.nk() - 1};
    const int d = int(f % 6) / 2;
    const int n1 = cells[(d + 1) % 3];
    const int c = int(it - cover[f].begin());
    return absl::InvalidArgumentError(absl::StrFormat(
        "zone '%s' face %s: cell (%d, %d) of the face has %d conditions (BCs "
        "that overlap, a BC on a connection, or connections that disagree)",
        g.zones[block], BlockFaceName(static_cast<BlockFace>(f % 6)), c % n1,
        c / n1, *it));
  }
  return absl::OkStatus();
}

std::string CgnsFieldName(const std::string& name, int component) {
  static const std::map<std::string, std::string> names = {
      {"density", "Density"},   {"velocity", "Velocity"},
      {"pressure", "Pressure"}, {"mach", "Mach"},
      {"cp", "CoefPressure"},   {"nu_tilde", "TurbulentSANuTilde"}};
  const auto it = names.find(name);
  std::string base = it != names.end() ? it->second : name;
  if (component >= 0) base += "XYZ"[component];
  return base;
}

}  // namespace

absl::StatusOr<CgnsGrid> ReadCgnsGrid(const std::string& path,
                                      int64_t max_points) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return absl::NotFoundError(absl::StrCat(path, ": no such file"));
  }
  int fn = -1;
  if (cg_open(path.c_str(), CG_MODE_READ, &fn) != CG_OK) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": not a CGNS file libcgns can read (", cg_get_error(), ")"));
  }
  CgnsFile file(fn);
  int bases = 0;
  if (cg_nbases(fn, &bases) != CG_OK || bases < 1) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": no CGNSBase_t"));
  }
  const int B = 1;
  int zone_count = 0;
  if (cg_nzones(fn, B, &zone_count) != CG_OK || zone_count < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": the base has no zones"));
  }
  std::vector<ZoneHeader> zones(zone_count);
  int64_t points = 0;
  for (int Z = 1; Z <= zone_count; ++Z) {
    char name[33] = {0};
    cgsize_t size[9] = {0};
    ZoneType_t type = ZoneTypeNull;
    int index_dim = 0;
    if (cg_zone_type(fn, B, Z, &type) != CG_OK ||
        cg_zone_read(fn, B, Z, name, size) != CG_OK ||
        cg_index_dim(fn, B, Z, &index_dim) != CG_OK) {
      return Failed(path, absl::StrFormat("zone %d", Z));
    }
    ZoneHeader& h = zones[Z - 1];
    h.name = name;
    if (type != Structured) {
      return absl::InvalidArgumentError(
          absl::StrFormat("%s: zone '%s' is %s; dynderiv runs structured zones",
                          path, name, cg_ZoneTypeName(type)));
    }
    if (index_dim != 3) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: zone '%s' has %d index directions; dynderiv runs 3-D zones "
          "(a 2-D case is one cell thick)",
          path, name, index_dim));
    }
    h.ni = int(size[0]);
    h.nj = int(size[1]);
    h.nk = int(size[2]);
    if (h.ni < 2 || h.nj < 2 || h.nk < 2) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: zone '%s' is %d x %d x %d nodes; every direction needs 2 or "
          "more",
          path, name, h.ni, h.nj, h.nk));
    }
    points += int64_t{h.ni} * h.nj * h.nk;
  }
  if (points > max_points) {
    return absl::ResourceExhaustedError(
        absl::StrFormat("%s: %d grid points, more than the %d allowed", path,
                        points, max_points));
  }
  CgnsGrid out;
  for (const ZoneHeader& h : zones) {
    out.zones.push_back(h.name);
    out.grid.blocks.emplace_back(h.ni, h.nj, h.nk);
  }
  const auto in_file = [&](absl::Status s) {
    return absl::Status(s.code(), absl::StrCat(path, ": ", s.message()));
  };
  const std::map<std::string, BCType_t> families = FamilyTypes(fn, B);
  for (int Z = 1; Z <= zone_count; ++Z) {
    const absl::Status s =
        ReadZoneCoordinates(fn, B, Z, zones[Z - 1], out.grid.blocks[Z - 1]);
    if (!s.ok()) return in_file(s);
  }
  for (int Z = 1; Z <= zone_count; ++Z) {
    absl::Status s =
        ReadZoneBoundaries(fn, B, Z, Z - 1, zones[Z - 1], families, out.grid);
    if (s.ok()) s = ReadZoneConnections(fn, B, Z, Z - 1, zones, out.grid);
    if (!s.ok()) return in_file(s);
  }
  if (absl::Status s = CheckNoOverlaps(out); !s.ok()) return in_file(s);
  out.grid = SeamInterfacesAsPeriodicPatches(std::move(out.grid));
  for (int b = 0; b < zone_count; ++b) {
    const BlockMetrics m = ComputeMetrics(out.grid.blocks[b]);
    double volume = 0.0;
    for (double v : m.volume) volume += v;
    if (volume >= 0.0) continue;
    auto flipped = ReindexBlock(out.grid, b, {-1, 2, 3});
    if (!flipped.ok()) return flipped.status();
    out.grid = std::move(*flipped);
    out.notes.push_back(absl::StrFormat(
        "zone '%s' was left-handed: its i direction is reversed",
        zones[b].name));
  }
  return out;
}

absl::Status WriteCgnsGrid(const StructuredGrid& input,
                           const std::vector<std::vector<CellField>>* fields,
                           const std::string& path) {
  const StructuredGrid grid = PeriodicPatchesAsInterfaces(input);
  int fn = -1;
  if (cg_open(path.c_str(), CG_MODE_WRITE, &fn) != CG_OK) {
    return absl::InternalError(
        absl::StrCat(path, ": cannot create (", cg_get_error(), ")"));
  }
  CgnsFile file(fn);
  int B = 0;
  if (cg_base_write(fn, "Base", 3, 3, &B) != CG_OK) {
    return Failed(path, "base");
  }
  const auto zone_name = [](int b) { return absl::StrFormat("block_%d", b); };
  for (size_t b = 0; b < grid.blocks.size(); ++b) {
    const StructuredBlock& block = grid.blocks[b];
    const cgsize_t size[9] = {block.ni(),
                              block.nj(),
                              block.nk(),
                              block.ni() - 1,
                              block.nj() - 1,
                              block.nk() - 1,
                              0,
                              0,
                              0};
    int Z = 0, C = 0;
    const std::string name = zone_name(int(b));
    if (cg_zone_write(fn, B, name.c_str(), size, Structured, &Z) != CG_OK ||
        cg_coord_write(fn, B, Z, RealDouble, "CoordinateX", block.x().data(),
                       &C) != CG_OK ||
        cg_coord_write(fn, B, Z, RealDouble, "CoordinateY", block.y().data(),
                       &C) != CG_OK ||
        cg_coord_write(fn, B, Z, RealDouble, "CoordinateZ", block.z().data(),
                       &C) != CG_OK) {
      return Failed(path, name);
    }
    int n = 0;
    for (const BoundaryPatch& p : grid.patches) {
      if (p.block != int(b)) continue;
      const NodeBox box = PatchBox(block, p);
      const cgsize_t range[6] = {box.lo[0] + 1, box.lo[1] + 1, box.lo[2] + 1,
                                 box.hi[0] + 1, box.hi[1] + 1, box.hi[2] + 1};
      const std::string bc =
          absl::StrFormat("%s_%d", BoundaryKindName(p.kind), n++);
      int BC = 0;
      if (cg_boco_write(fn, B, Z, bc.c_str(), TypeOf(p.kind), PointRange, 2,
                        range, &BC) != CG_OK) {
        return Failed(path, absl::StrCat(name, " ", bc));
      }
    }
    if (fields == nullptr) continue;
    int S = 0;
    if (cg_sol_write(fn, B, Z, "FlowSolution", CellCenter, &S) != CG_OK) {
      return Failed(path, absl::StrCat(name, " FlowSolution"));
    }
    for (const CellField& f : (*fields)[b]) {
      for (int c = 0; c < f.components; ++c) {
        std::vector<double> values(f.values.size() / f.components);
        for (size_t m = 0; m < values.size(); ++m) {
          values[m] = f.values[m * f.components + c];
        }
        const std::string field =
            CgnsFieldName(f.name, f.components == 1 ? -1 : c);
        int F = 0;
        if (cg_field_write(fn, B, Z, S, RealDouble, field.c_str(),
                           values.data(), &F) != CG_OK) {
          return Failed(path, absl::StrCat(name, " ", field));
        }
      }
    }
  }
  for (size_t n = 0; n < grid.interfaces.size(); ++n) {
    const BlockInterface& c = grid.interfaces[n];
    const BlockInterface sides[2] = {c, Reversed(c)};
    for (int k = 0; k < 2; ++k) {
      const BlockInterface& side = sides[k];
      const cgsize_t range[6] = {side.begin[0] + 1, side.begin[1] + 1,
                                 side.begin[2] + 1, side.end[0] + 1,
                                 side.end[1] + 1,   side.end[2] + 1};
      const cgsize_t donor[6] = {
          side.donor_begin[0] + 1, side.donor_begin[1] + 1,
          side.donor_begin[2] + 1, side.donor_end[0] + 1,
          side.donor_end[1] + 1,   side.donor_end[2] + 1};
      const std::string name =
          absl::StrFormat("connection_%d%s", n, k == 0 ? "" : "_donor");
      int I = 0;
      if (cg_1to1_write(fn, B, side.block + 1, name.c_str(),
                        zone_name(side.donor).c_str(), range, donor,
                        side.transform.data(), &I) != CG_OK) {
        return Failed(path, name);
      }
      if (side.translation.norm() > 0.0) {
        const float zero[3] = {0, 0, 0};
        const float t[3] = {float(side.translation.x()),
                            float(side.translation.y()),
                            float(side.translation.z())};
        if (cg_1to1_periodic_write(fn, B, side.block + 1, I, zero, zero, t) !=
            CG_OK) {
          return Failed(path, name);
        }
      }
    }
  }
  if (file.Close() != CG_OK) return Failed(path, "close");
  return absl::OkStatus();
}

}  // namespace dynderiv::grid
