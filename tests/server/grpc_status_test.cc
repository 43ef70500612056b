#include "server/grpc_status.h"

#include <gtest/gtest.h>

#include "dynderiv/v1/wire_compat.pb.h"
#include "solver/status/field_violation.h"

namespace dynderiv::server {
namespace {

TEST(GrpcStatusTest, InvalidArgumentCarriesABadRequestInTheStandardWireForm) {
  FieldViolationList list;
  list.Add("spec.flow.mach", "0.5", "must be > 1");
  list.Add("spec.numerics.cfl", "-1", "must be in (0, 10000]");
  const grpc::Status s = ToGrpcStatus(list.ToStatus());
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(),
            "2 fields are invalid: spec.flow.mach = 0.5: must be > 1; "
            "spec.numerics.cfl = -1: must be in (0, 10000]");
  v1::ErrorStatus details;
  ASSERT_TRUE(details.ParseFromString(s.error_details()));
  EXPECT_EQ(details.code(), 3);
  ASSERT_EQ(details.details_size(), 1);
  EXPECT_EQ(details.details(0).type_url(),
            "type.googleapis.com/google.rpc.BadRequest");
  v1::BadRequest bad;
  ASSERT_TRUE(bad.ParseFromString(details.details(0).value()));
  ASSERT_EQ(bad.field_violations_size(), 2);
  EXPECT_EQ(bad.field_violations(0).field(), "spec.flow.mach");
  EXPECT_EQ(bad.field_violations(0).description(),
            "spec.flow.mach = 0.5: must be > 1");
  EXPECT_EQ(bad.field_violations(1).field(), "spec.numerics.cfl");
  // No violations: one without a field, the message as description.
  const grpc::Status plain =
      ToGrpcStatus(absl::InvalidArgumentError("bad page token"));
  ASSERT_TRUE(details.ParseFromString(plain.error_details()));
  ASSERT_TRUE(bad.ParseFromString(details.details(0).value()));
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "");
  EXPECT_EQ(bad.field_violations(0).description(), "bad page token");
  const grpc::Status other = ToGrpcStatus(absl::NotFoundError("no case"));
  EXPECT_EQ(other.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_TRUE(other.error_details().empty());
}

}  // namespace
}  // namespace dynderiv::server
