#include "solver/ident/history_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

namespace dynderiv::ident {
namespace {

using ::testing::HasSubstr;

absl::StatusOr<TimeHistory> Parse(const std::string& text) {
  std::istringstream in(text);
  return ReadHistoryCsv(in, "h.csv");
}

TEST(HistoryCsvTest, ReadsColumnsByHeaderNameAndKeepsUnknownOnes) {
  auto h = Parse(
      "# from a rig\n"
      "Cm, t ,alpha_deg,rig_temp\n"
      "0.1,0.0,1.0,20\n"
      "\n"
      "0.2,0.5,1.5,21\n");
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->size(), 2u);
  EXPECT_DOUBLE_EQ(h->time()[1], 0.5);
  EXPECT_DOUBLE_EQ(h->Channel("Cm")[1], 0.2);
  EXPECT_DOUBLE_EQ(h->Channel("alpha_deg")[0], 1.0);
  EXPECT_TRUE(h->Has("rig_temp"));
}

TEST(HistoryCsvTest, MissingTimeColumnIsNamed) {
  auto h = Parse("time,Cm\n0,1\n");
  ASSERT_FALSE(h.ok());
  EXPECT_THAT(h.status().message(), HasSubstr("no column 't'"));
}

TEST(HistoryCsvTest, NanIsRejectedWithLineAndColumn) {
  auto h = Parse("t,Cm\n0,1\n1,nan\n");
  ASSERT_FALSE(h.ok());
  EXPECT_THAT(h.status().message(), HasSubstr("h.csv:3"));
  EXPECT_THAT(h.status().message(), HasSubstr("'Cm'"));
  EXPECT_THAT(h.status().message(), HasSubstr("not a finite number"));
}

TEST(HistoryCsvTest, TextIsRejected) {
  auto h = Parse("t,Cm\n0,abc\n");
  ASSERT_FALSE(h.ok());
  EXPECT_THAT(h.status().message(), HasSubstr("'abc'"));
}

TEST(HistoryCsvTest, NonMonotonicTimeIsRejected) {
  auto h = Parse("t,Cm\n0,1\n2,1\n1.5,1\n");
  ASSERT_FALSE(h.ok());
  EXPECT_THAT(h.status().message(), HasSubstr("increase strictly"));
  EXPECT_THAT(h.status().message(), HasSubstr("h.csv:4"));
}

TEST(HistoryCsvTest, RaggedRowIsRejected) {
  auto h = Parse("t,Cm\n0,1\n1\n");
  ASSERT_FALSE(h.ok());
  EXPECT_THAT(h.status().message(), HasSubstr("1 fields"));
}

TEST(HistoryCsvTest, DuplicateAndEmptyHeaders) {
  EXPECT_THAT(Parse("t,Cm,Cm\n0,1,1\n").status().message(),
              HasSubstr("appears twice"));
  EXPECT_THAT(Parse("").status().message(), HasSubstr("no header"));
  EXPECT_THAT(Parse("t,Cm\n").status().message(), HasSubstr("no data rows"));
}

TEST(HistoryCsvTest, WriteThenReadIsExact) {
  const TimeHistory h({0.0, 0.1, 0.30000000000000004},
                      {{"Cm", {1.0 / 3.0, -2e-17, 5.0}}, {"q", {0, 1, 2}}});
  std::stringstream io;
  ASSERT_TRUE(WriteHistoryCsv(h, {"made by a test"}, io).ok());
  auto back = ReadHistoryCsv(io, "round-trip");
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->time(), h.time());
  EXPECT_EQ(back->Channel("Cm"), h.Channel("Cm"));
  EXPECT_EQ(back->Channel("q"), h.Channel("q"));
}

TEST(HistoryCsvTest, MissingFileIsNotFound) {
  auto h = ReadHistoryCsvFile("/nonexistent/dir/h.csv");
  ASSERT_FALSE(h.ok());
  EXPECT_TRUE(absl::IsNotFound(h.status()));
}

}  // namespace
}  // namespace dynderiv::ident
