#include "server/grpc_status.h"

#include <gtest/gtest.h>

#include "dynderiv/v1/wire_compat.pb.h"

namespace dynderiv::server {
namespace {

TEST(GrpcStatusTest, LeadingFieldPathIsTheSpecPathAMessageStartsWith) {
  EXPECT_EQ(LeadingFieldPath("motion.pitch.amplitude_deg = 25 is outside"),
            "motion.pitch.amplitude_deg");
  EXPECT_EQ(LeadingFieldPath("tags[3] has 65 characters"), "tags[3]");
  EXPECT_EQ(LeadingFieldPath("grid: 5 cells"), "grid");
  EXPECT_EQ(LeadingFieldPath("The queue is full"), "");
  EXPECT_EQ(LeadingFieldPath("word"), "");
}

TEST(GrpcStatusTest, InvalidArgumentCarriesABadRequestInTheStandardWireForm) {
  const grpc::Status s = ToGrpcStatus(
      absl::InvalidArgumentError("flow.mach = 0.5 must be > 1"), "spec.");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(), "flow.mach = 0.5 must be > 1");
  v1::ErrorStatus details;
  ASSERT_TRUE(details.ParseFromString(s.error_details()));
  EXPECT_EQ(details.code(), 3);
  ASSERT_EQ(details.details_size(), 1);
  EXPECT_EQ(details.details(0).type_url(),
            "type.googleapis.com/google.rpc.BadRequest");
  v1::BadRequest bad;
  ASSERT_TRUE(bad.ParseFromString(details.details(0).value()));
  EXPECT_EQ(bad.field_violations(0).field(), "spec.flow.mach");
  const grpc::Status other = ToGrpcStatus(absl::NotFoundError("no case"));
  EXPECT_EQ(other.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_TRUE(other.error_details().empty());
}

}  // namespace
}  // namespace dynderiv::server
