// Case files are the proto3 JSON mapping of CaseSpec with snake_case names.
#include <gmock/gmock.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynderiv/v1/case.pb.h"
#include "dynderiv/v1/service.pb.h"

namespace dynderiv {
namespace {

using ::testing::HasSubstr;
namespace pbu = google::protobuf::util;

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(CaseProtoTest, EveryBundledCaseFileParsesAndRoundTrips) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(DYNDERIV_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    v1::CaseSpec spec;
    const auto status = pbu::JsonStringToMessage(Slurp(entry.path()), &spec);
    ASSERT_TRUE(status.ok()) << entry.path() << ": " << status.ToString();
    EXPECT_FALSE(spec.name().empty());
    EXPECT_NE(spec.geometry().shape_case(), v1::Geometry::SHAPE_NOT_SET);
    EXPECT_NE(spec.motion().kind_case(), v1::MotionSpec::KIND_NOT_SET);

    pbu::JsonPrintOptions print;
    print.preserve_proto_field_names = true;
    std::string json;
    ASSERT_TRUE(pbu::MessageToJsonString(spec, &json, print).ok());
    EXPECT_THAT(json, HasSubstr("\"reference\""));
    v1::CaseSpec again;
    ASSERT_TRUE(pbu::JsonStringToMessage(json, &again).ok());
    EXPECT_EQ(again.SerializeAsString(), spec.SerializeAsString());
  }
  EXPECT_GE(files, 3);
}

TEST(CaseProtoTest, UnknownFieldIsRejectedByName) {
  v1::CaseSpec spec;
  const auto status =
      pbu::JsonStringToMessage(R"({"name": "x", "flow": {"mack": 2}})", &spec);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(std::string(status.message()), HasSubstr("mack"));
}

TEST(CaseProtoTest, ServiceHasTheRpcsOfTheDesign) {
  const auto* service =
      v1::GetCaseRequest::descriptor()->file()->FindServiceByName(
          "DerivativeService");
  ASSERT_NE(service, nullptr);
  std::vector<std::string> names;
  for (int i = 0; i < service->method_count(); ++i) {
    names.push_back(service->method(i)->name());
  }
  // DESIGN.md's eight, and issue 16's grid uploads.
  EXPECT_THAT(names, ::testing::UnorderedElementsAre(
                         "SubmitCase", "GetCase", "ListCases", "CancelCase",
                         "WatchCase", "GetTimeHistory", "GetDerivatives",
                         "QueryDerivatives", "UploadGrid", "GetGrid",
                         "ListGrids", "DeleteGrid"));
  EXPECT_TRUE(service->FindMethodByName("WatchCase")->server_streaming());
  EXPECT_TRUE(service->FindMethodByName("UploadGrid")->client_streaming());
  EXPECT_TRUE(service->FindMethodByName("GetTimeHistory")->server_streaming());
}

}  // namespace
}  // namespace dynderiv
