// calibration_file_test.cpp — the calibration file through protobuf's JSON mapping and binary
// message (rlw/calibration/calibration_file.hpp).
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "rlw/calibration/calibration_file.hpp"
#include "rlw/core/units.hpp"

namespace rlw {
namespace {

CalibrationRecord sample() {
  CalibrationRecord r;
  r.date = "2026-12-14T09:30:00Z";
  r.result.procedure = CalibrationProcedure::kLaserTool;
  r.result.implementation = "thesis";
  r.result.nominal = Pose::fromXyzEulerDeg(-257, 12, 163, 0, 90, -90);
  r.result.estimate = Pose::fromXyzEulerDeg(-256.41, 13.72, 162.11, -20.69, -89.52, 69.31);
  r.result.converged = true;
  r.result.iterations.push_back({CalibrationStep::kOrientation, 1, 0.0, degToRad(0.52), 0.04, "px"});
  r.result.iterations.push_back({CalibrationStep::kPosition, 2, 0.012, 0.0, 0.002, "mm"});
  r.result.residuals.push_back({"position_fit_rms_mm", 0.002, 0.01});
  r.result.camera = CoaxialCameraModel{59.8, 59.6, degToRad(-90.5), 331.7, 236.4, 1.0};
  r.result.focal_offset_mm = 0.8;
  return r;
}

void expectSame(const CalibrationRecord& a, const CalibrationRecord& b) {
  EXPECT_EQ(a.date, b.date);
  EXPECT_EQ(a.result.procedure, b.result.procedure);
  EXPECT_EQ(a.result.implementation, b.result.implementation);
  EXPECT_TRUE(a.result.nominal.isApprox(b.result.nominal, 1e-9, 1e-12));
  EXPECT_TRUE(a.result.estimate.isApprox(b.result.estimate, 1e-9, 1e-12));
  EXPECT_EQ(a.result.converged, b.result.converged);
  ASSERT_EQ(a.result.iterations.size(), b.result.iterations.size());
  EXPECT_EQ(b.result.iterations[1].step, CalibrationStep::kPosition);
  EXPECT_NEAR(b.result.iterations[0].correction_rad, degToRad(0.52), 1e-15);
  ASSERT_TRUE(b.result.camera);
  EXPECT_NEAR(b.result.camera->phi_rad, degToRad(-90.5), 1e-15);
  EXPECT_EQ(b.result.focal_offset_mm, 0.8);
}

TEST(CalibrationFile, JsonRoundTrips) {
  const CalibrationRecord r = sample();
  const std::string json = calibrationToJson(r);
  EXPECT_NE(json.find("\"transform\":\"T_N_L\""), std::string::npos);
  EXPECT_NE(json.find("\"date\":\"2026-12-14T09:30:00Z\""), std::string::npos);
  const Result<CalibrationRecord> back = calibrationFromJson(json);
  ASSERT_TRUE(back.ok()) << back.error().message();
  expectSame(r, *back);
}

TEST(CalibrationFile, BinaryRoundTripsAndAFailureIsKept) {
  CalibrationRecord r = sample();
  r.result.converged = false;
  r.result.error = CalibrationError{CalibrationStep::kPosition, CalibrationFailure::kSpotNotFound,
                                    Error(ErrorKind::kNotFound, "no spot at rotation 3")};
  const Result<CalibrationRecord> back = calibrationFromBinary(calibrationToBinary(r));
  ASSERT_TRUE(back.ok());
  ASSERT_TRUE(back->result.error);
  EXPECT_EQ(back->result.error->failure, CalibrationFailure::kSpotNotFound);
  EXPECT_EQ(back->result.error->detail.kind(), ErrorKind::kNotFound);
  EXPECT_EQ(back->result.error->describe(), "position: spot-not-found: no spot at rotation 3");
}

TEST(CalibrationFile, BadInputIsATypedError) {
  EXPECT_EQ(calibrationFromJson("{").error().kind(), ErrorKind::kParse);
  EXPECT_EQ(calibrationFromJson("{\"procedure\":\"laser-tool\",\"colour\":1}").error().kind(), ErrorKind::kParse);
  const Result<CalibrationRecord> unknown = calibrationFromJson("{\"procedure\":\"laser\"}");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(std::string(unknown.error().message()).find("laser-tool, sensor-tool, combined"), std::string::npos);
  const Result<CalibrationRecord> short_pose =
      calibrationFromJson("{\"procedure\":\"sensor-tool\",\"nominal_mm_deg\":[1,2,3],\"estimate_mm_deg\":[1,2,3,4,5,6]}");
  ASSERT_FALSE(short_pose.ok());
  EXPECT_NE(std::string(short_pose.error().message()).find("nominal_mm_deg has 3 values"), std::string::npos);
  EXPECT_EQ(calibrationFromBinary("\xff\xff\xff").error().kind(), ErrorKind::kParse);
}

TEST(CalibrationFile, WritesAtomicallyAndReadsBack) {
  const std::string path = ::testing::TempDir() + "rlw_calibration_file_test.json";
  ASSERT_TRUE(writeCalibrationFile(path, sample()).ok());
  const Result<CalibrationRecord> back = readCalibrationFile(path);
  ASSERT_TRUE(back.ok());
  expectSame(sample(), *back);
  std::ifstream tmp(path + ".tmp");
  EXPECT_FALSE(tmp.good());  // nothing left beside it
  const Status bad = writeCalibrationFile("/nonexistent-dir/x.json", sample());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind(), ErrorKind::kIo);
  std::remove(path.c_str());
  EXPECT_EQ(readCalibrationFile(path).error().kind(), ErrorKind::kIo);
}

}  // namespace
}  // namespace rlw
