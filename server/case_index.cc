#include "server/case_index.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>

#include "absl/strings/str_cat.h"
#include "solver/spec/geometry_from_spec.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

v1::GeometryFamily FamilyOf(const std::string& key) {
  if (key == "sharp_cone") return v1::SHARP_CONE;
  if (key == "blunt_cone") return v1::BLUNT_CONE;
  if (key == "ogive_cylinder") return v1::OGIVE_CYLINDER;
  if (key == "profile") return v1::PROFILE;
  if (key == "section") return v1::SECTION;
  if (key == "cone_cylinder") return v1::CONE_CYLINDER;
  if (key == "finned_body") return v1::FINNED_BODY;
  return v1::GEOMETRY_FAMILY_UNSPECIFIED;
}

// The set numeric scalars of the geometry's oneof message, by path.
void CollectParameters(const google::protobuf::Message& message,
                       const std::string& prefix,
                       std::map<std::string, double>& out) {
  using google::protobuf::FieldDescriptor;
  const auto* reflection = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const FieldDescriptor* f : fields) {
    if (f->is_repeated()) continue;
    const std::string path = absl::StrCat(prefix, f->name());
    switch (f->cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        out[path] = reflection->GetDouble(message, f);
        break;
      case FieldDescriptor::CPPTYPE_FLOAT:
        out[path] = reflection->GetFloat(message, f);
        break;
      case FieldDescriptor::CPPTYPE_INT32:
        out[path] = reflection->GetInt32(message, f);
        break;
      case FieldDescriptor::CPPTYPE_UINT32:
        out[path] = reflection->GetUInt32(message, f);
        break;
      case FieldDescriptor::CPPTYPE_BOOL:
        out[path] = reflection->GetBool(message, f) ? 1.0 : 0.0;
        break;
      case FieldDescriptor::CPPTYPE_MESSAGE:
        CollectParameters(reflection->GetMessage(message, f),
                          absl::StrCat(path, "."), out);
        break;
      default:
        break;
    }
  }
}

}  // namespace

absl::StatusOr<CaseIndex> IndexCase(const v1::CaseSpec& spec,
                                    const spec::RunPlan& plan,
                                    int64_t grid_cells) {
  ASSIGN_OR_RETURN(auto geometry, spec::GeometryFromSpec(spec.geometry()));
  CaseIndex index;
  index.family = FamilyOf(geometry.family);
  index.motion = spec::MotionKindName(plan.kind);
  index.mach = spec.flow().mach();
  index.alpha_deg = spec.flow().alpha_deg() + plan.mean_deg;
  index.reduced_frequency = plan.reduced_frequency;
  index.amplitude_deg = plan.kind == spec::MotionKind::kFree
                            ? spec.motion().free().initial_deg()
                            : plan.amplitude_deg;
  const double x = spec.reference().moment_center().x();
  if (geometry.body) {
    index.cg_x_fraction =
        (x - geometry.body->NoseX()) / geometry.body->Length();
  } else if (geometry.natural_length > 0.0) {
    index.cg_x_fraction = x / geometry.natural_length;
  }
  index.grid_cells = grid_cells;
  index.flow_model = StoredFlowModel(spec.flow().model());
  index.time_method = StoredTimeMethod(spec);
  index.sa_compressibility_correction =
      spec.flow().sa_compressibility_correction();
  const auto* reflection = spec.geometry().GetReflection();
  const auto* oneof = spec.geometry().GetDescriptor()->FindOneofByName("shape");
  const auto* shape =
      oneof ? reflection->GetOneofFieldDescriptor(spec.geometry(), oneof)
            : nullptr;
  if (shape != nullptr) {
    CollectParameters(reflection->GetMessage(spec.geometry(), shape),
                      absl::StrCat(shape->name(), "."),
                      index.geometry_parameters);
  }
  return index;
}

}  // namespace dynderiv::server
