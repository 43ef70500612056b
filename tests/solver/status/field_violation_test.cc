#include "solver/status/field_violation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace dynderiv {
namespace {

TEST(FieldViolationTest, RoundTripsThroughThePayload) {
  const auto v =
      FieldViolationsOf(InvalidField("flow.mach", "-2", "must be in (0, 30]"));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "flow.mach");
  EXPECT_EQ(v[0].value, "-2");
  EXPECT_EQ(v[0].allowed, "must be in (0, 30]");
}

// A web query parameter named "param.\xff_min" is echoed in the violation;
// protobuf would refuse to parse a payload holding those bytes, and the
// client would get the message with no violation at all (found by
// web_query_fuzz).
TEST(FieldViolationTest, BytesThatAreNotUtf8AreReplacedNotLost) {
  const std::string bad = "param.\xff\xfe_min";
  const absl::Status s =
      InvalidField(bad, "\xc0\xaf", "a known geometry parameter");
  const auto v = FieldViolationsOf(s);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "param.\xEF\xBF\xBD\xEF\xBF\xBD_min");
  EXPECT_EQ(v[0].value, "\xEF\xBF\xBD\xEF\xBF\xBD");  // an overlong '/'
  EXPECT_THAT(std::string(s.message()), ::testing::HasSubstr("param."));
}

TEST(FieldViolationTest, WellFormedUtf8IsKept) {
  // 2-, 3- and 4-byte sequences: "α", "°", "€", U+1F680.
  const std::string text = "\xCE\xB1 \xC2\xB0 \xE2\x82\xAC \xF0\x9F\x9A\x80";
  const auto v = FieldViolationsOf(InvalidField("name", text, "ok"));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].value, text);
}

TEST(FieldViolationTest, SurrogatesAndTruncatedSequencesAreReplaced) {
  const auto v = FieldViolationsOf(
      InvalidField("name", "\xED\xA0\x80|\xE2\x82", "ok"));  // U+D800, cut €
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].value,
            "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD|\xEF\xBF\xBD\xEF\xBF\xBD");
}

}  // namespace
}  // namespace dynderiv
