#include "solver/theory/case_estimates.h"

#include "solver/flow/freestream_spec.h"
#include "solver/geometry/geometry_from_spec.h"
#include "solver/grid/grid_from_spec.h"
#include "solver/theory/newtonian_theory.h"
#include "solver/theory/slender_body_theory.h"
#include "solver/theory/thin_section_theory.h"

namespace dynderiv::theory {
namespace {

ThinSection ThinSectionOf(const v1::Section& spec) {
  ThinSection s;
  s.chord = spec.chord();
  switch (spec.shape()) {
    case v1::Section::DIAMOND:
      s.thickness = ThinSection::Thickness::kDiamond;
      break;
    case v1::Section::BICONVEX:
      s.thickness = ThinSection::Thickness::kBiconvex;
      break;
    default:
      s.thickness = ThinSection::Thickness::kNone;
  }
  s.thickness_ratio = spec.thickness_ratio();
  return s;
}

}  // namespace

absl::StatusOr<std::vector<TheoryEstimate>> EstimatesForCase(
    const v1::CaseSpec& spec) {
  auto freestream = flow::FreestreamFromSpec(spec.flow());
  if (!freestream.ok()) return freestream.status();
  auto geometry = geometry::GeometryFromSpec(spec.geometry());
  if (!geometry.ok()) return geometry.status();
  auto lref = grid::ReferenceLength(spec);
  if (!lref.ok()) return lref.status();
  auto sref = grid::ReferenceArea(spec, *lref);
  if (!sref.ok()) return sref.status();
  ReferenceFrame frame;
  frame.length = *lref;
  frame.area = *sref;
  frame.moment_x = spec.reference().moment_center().x();
  std::vector<TheoryEstimate> out;
  if (freestream->mach <= 1.0) return out;
  if (geometry->body) {
    out.push_back(SlenderBodyEstimate(*geometry->body, frame));
    out.push_back(NewtonianEstimate(*geometry->body, freestream->mach,
                                    freestream->gamma, frame));
  } else {
    ThinSection s = ThinSectionOf(spec.geometry().section());
    s.pivot_fraction = frame.moment_x / s.chord;
    out.push_back(LinearSupersonicEstimate(s, freestream->mach,
                                           freestream->gamma, frame));
    if (spec.geometry().section().shape() == v1::Section::NACA_4DIGIT) {
      out.back().notes.push_back(
          "NACA section: no thickness correction (flat-plate values)");
    }
    out.push_back(PistonTheoryEstimate(s, freestream->mach, frame));
  }
  return out;
}

}  // namespace dynderiv::theory
