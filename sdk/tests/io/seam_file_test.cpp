// seam_file_test.cpp — seam-file JSON round trip and its errors (rlw/io/seam_file.hpp).
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "rlw/core/input_limits.hpp"
#include "rlw/io/seam_file.hpp"

namespace rlw {
namespace {

TEST(SeamFile, RoundTripsExactly) {
  const std::vector<SeamBasePoint> points = {
      {Eigen::Vector3d(550.0, -100.0, -150.0), Eigen::Vector3d(0, 0, 1)},
      {Eigen::Vector3d(550.1234567890123, -99.9, -150.0), Eigen::Vector3d(0.6, 0.0, 0.8)}};
  const std::string json = seamPointsToJson(points);
  EXPECT_EQ(json.rfind("{\"points\":[{\"position_mm\":[550,-100,-150],\"normal\":[0,0,1]}", 0), 0U) << json;
  const Result<std::vector<SeamBasePoint>> back = parseSeamPointsJson(json);
  ASSERT_TRUE(back.ok()) << back.error().describe();
  ASSERT_EQ(back->size(), 2U);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ((*back)[i].position_mm, points[i].position_mm);
    EXPECT_EQ((*back)[i].normal, points[i].normal);
  }
}

TEST(SeamFile, RejectsMalformedJsonUnknownFieldsAndShortVectors) {
  const auto bad_json = parseSeamPointsJson("{\"points\": [");
  ASSERT_FALSE(bad_json.ok());
  EXPECT_EQ(bad_json.error().kind(), ErrorKind::kParse);

  const auto unknown = parseSeamPointsJson(R"({"pts":[]})");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().kind(), ErrorKind::kParse);

  const auto short_vector =
      parseSeamPointsJson(R"({"points":[{"position_mm":[1,2,3],"normal":[0,0,1]},{"position_mm":[1,2],"normal":[0,0,1]}]})");
  ASSERT_FALSE(short_vector.ok());
  EXPECT_EQ(short_vector.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(short_vector.error().message(), "seam point 1: position_mm has 2 values; give exactly 3");
}

TEST(SeamFile, SaysInPlainWordsWhereAFileDiffersFromTheFormat) {
  // Each case once gave protobuf's own words ("Root element must be a message", "Cannot find
  // field", "invalid value 3 for type type.googleapis.com/...", "TYPE_DOUBLE").
  const std::pair<std::string, std::string> cases[] = {
      {"[1,2]", "the file holds a list, not an object; a seam file is {\"points\":[{\"position_mm\":[x,y,z],"
                "\"normal\":[nx,ny,nz]}, ...]}"},
      {R"({"pts":[]})", "unknown field \"pts\" at the top; a seam file is {\"points\":[{\"position_mm\":[x,y,z],"
                        "\"normal\":[nx,ny,nz]}, ...]}"},
      {R"({"points":{"a":1}})", "\"points\" is an object; give a list of points"},
      {R"({"points":[3]})", "seam point 0 is the number 3; give {\"position_mm\":[x,y,z],\"normal\":[nx,ny,nz]}"},
      {R"({"points":[{"position_mm":[1,0,0],"normal":[0,0,1],"colour":1}]})",
       "seam point 0: unknown field \"colour\"; a point has \"position_mm\" and \"normal\""},
      {R"({"points":[{"position_mm":[1,0,0]},{"position_mm":["a",0,0]}]})",
       "seam point 1: position_mm[0] is the text \"a\"; give a number in mm"},
      {R"({"points":[{"normal":true}]})", "seam point 0: normal is true; give a list of 3 numbers"},
      {"", "the seam file is empty; expected {\"points\":[{\"position_mm\":[x,y,z],\"normal\":[nx,ny,nz]}, ...]}"},
  };
  for (const auto& [json, message] : cases) {
    const auto r = parseSeamPointsJson(json);
    ASSERT_FALSE(r.ok()) << json;
    EXPECT_EQ(r.error().kind(), ErrorKind::kParse) << json;
    EXPECT_EQ(r.error().message(), message) << json;
  }
  // A syntax error: the parser's first line only, its bytes made printable: one line.
  const auto syntax = parseSeamPointsJson("{\"points\" \n\x1b[31m 3}");
  ASSERT_FALSE(syntax.ok());
  const std::string_view m = syntax.error().message();
  EXPECT_EQ(m.rfind("the seam file is not valid JSON (", 0), 0U) << m;
  EXPECT_EQ(m.find('\n'), std::string_view::npos) << m;
  EXPECT_EQ(m.find('\x1b'), std::string_view::npos) << m;
}

TEST(SeamFile, RefusesCoordinatesBeyondTheWorkspaceByOrdersOfMagnitude) {
  const auto far = parseSeamPointsJson(R"({"points":[{"position_mm":[1e308,0,0],"normal":[0,0,1]}]})");
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(far.error().message(), "seam point 0: position_mm[0] is 1e+308; give a number in [-10000, 10000] mm");
  // The ends of the range are accepted; NaN (a string the JSON mapping takes) is not.
  EXPECT_TRUE(parseSeamPointsJson(R"({"points":[{"position_mm":[10000,-10000,0],"normal":[0,0,1]}]})").ok());
  EXPECT_FALSE(parseSeamPointsJson(R"({"points":[{"position_mm":[10000.5,0,0],"normal":[0,0,1]}]})").ok());
  EXPECT_FALSE(parseSeamPointsJson(R"({"points":[{"position_mm":["NaN",0,0],"normal":[0,0,1]}]})").ok());
}

TEST(SeamFile, ALargerFileThanTheLimitIsRefusedBeforeParsing) {
  const std::string path = testing::TempDir() + "rlw_seam_too_large.json";
  {
    std::ofstream out(path, std::ios::binary);
    const std::string block(1 << 20, ' ');
    for (std::size_t i = 0; i <= kMaxSeamFileBytes >> 20U; ++i) out << block;
  }
  const auto r = readSeamFile(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(r.error().message().find("is larger than 16777216 bytes"), std::string_view::npos) << r.error().message();
  std::remove(path.c_str());
  const auto directory = readSeamFile("/");
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(directory.error().message(), "seam file '/' is a directory; give a file");
}

TEST(SeamFile, MissingFileIsAnIoError) {
  const auto r = readSeamFile("/nonexistent/seam.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::kIo);
}

}  // namespace
}  // namespace rlw
