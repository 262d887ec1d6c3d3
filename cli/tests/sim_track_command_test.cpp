// sim_track_command_test.cpp — `rlw sim teach`, `rlw sim track` and `rlw sim weld`: the scored weld of the emulated
// experiments (docs/tracking.md), the CSV's header and rows, the SVG, progress on standard error, and
// usage errors for unknown names; a run that stops short exits 1 in both commands.
#include "run_rlw.hpp"
#include "tracking_output.hpp"

namespace rlw::cli::test {
namespace {

double statistic(const google::protobuf::Struct& json, const std::string& key, const std::string& which) {
  return json.fields().at(key).struct_value().fields().at(which).number_value();
}

TEST(SimTrack, TracksTheLineAndWritesTheWeldRecord) {
  const std::string csv = ::testing::TempDir() + "rlw_sim_track.csv";
  const std::string svg = ::testing::TempDir() + "rlw_sim_track.svg";
  const Outcome o = runRlw({"sim", "track", "--seam", "line", "--mode", "realtime-track", "--csv", csv, "--svg", svg});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_TRUE(json.fields().at("completed").bool_value());
  EXPECT_LT(statistic(json, "lateral_error_mm", "max"), 0.05);
  EXPECT_LT(statistic(json, "focal_error_mm", "max"), 0.05);
  EXPECT_GT(field(json, "length_welded_mm"), 199.0);
  EXPECT_NEAR(field(json, "seam_length_mm"), 200.0, 1e-9);
  EXPECT_GT(field(json, "points"), 15.0);
  EXPECT_GT(field(json, "duration_s"), 2.0);
  EXPECT_GT(json.fields().at("dropped").struct_value().fields().at("offsheet").number_value(), 0.0);
  EXPECT_NE(o.err.find("rlw sim track: sensor at"), std::string::npos);  // progress
  const std::vector<std::string> rows = lines(readFile(csv));
  ASSERT_GT(rows.size(), 500U);  // 2.1 s of welding at 4 ms
  EXPECT_EQ(rows[0],
            "t_s,seam_at_mm,seam_x_mm,seam_y_mm,seam_z_mm,focal_x_mm,focal_y_mm,focal_z_mm,lateral_mm,focal_mm,on_seam");
  EXPECT_NE(readFile(svg).find("<svg"), std::string::npos);
}

TEST(SimTrack, TheCorrectionCutsTheCurvedSineError) {
  const Outcome plain = runRlw({"sim", "track", "--seam", "curved-sine", "--mode", "realtime-track", "--robot-errors",
                                "encoder-offsets"});
  const Outcome corrected = runRlw({"sim", "track", "--seam", "curved-sine", "--mode", "realtime-track",
                                    "--robot-errors", "encoder-offsets", "--compensate"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  ASSERT_EQ(corrected.code, 0) << corrected.err;
  EXPECT_GT(statistic(parseJson(plain.out), "lateral_error_mm", "max"), 0.25);
  EXPECT_LT(statistic(parseJson(corrected.out), "lateral_error_mm", "max"), 0.1);
  EXPECT_TRUE(parseJson(corrected.out).fields().at("compensate").bool_value());
}

TEST(SimTrack, ARunThatStopsShortIsNoWeldToPassAsInSimWeld) {
  // Both commands exit by weldCompleted: 1 for a run that failed midway (its error) and for one the
  // tracker's safety rules stopped short of the seam's end without an error (completed false) —
  // which no emulated `sim track` run does, but `sim weld --tools nominal` below does.
  TrackingExperimentResult r;
  r.report.completed = true;
  EXPECT_TRUE(weldCompleted(r).ok());
  r.report.completed = false;
  r.report.results = 40;
  r.score.length_welded_mm = 80.0;
  r.score.seam_length_mm = 200.0;
  const Status stopped = weldCompleted(r);
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.error().kind(), ErrorKind::kRefused);
  EXPECT_EQ(stopped.error().message(),
            "the weld stopped after 80.0 of 200.0 mm: the tracker accepted 0 of 40 results (the output's \"dropped\" "
            "says why)");
  r.report.error = Error(ErrorKind::kDisconnected, "the sensor went away");
  EXPECT_EQ(weldCompleted(r).error().kind(), ErrorKind::kDisconnected);
}

TEST(SimTrack, UnknownNamesAreUsageErrors) {
  EXPECT_EQ(runRlw({"sim", "track", "--seam", "sine", "--mode", "realtime-track"}).code, 2);
  EXPECT_EQ(runRlw({"sim", "track", "--seam", "line", "--mode", "offline"}).code, 2);
  EXPECT_EQ(runRlw({"sim", "track", "--seam", "line"}).code, 2);
  EXPECT_EQ(runRlw({"sim", "track", "--seam", "line", "--mode", "realtime-track", "--robot-errors", "nominal"}).code, 2);
}

TEST(SimTeach, TeachesAndReteachesTheCornerWithinTheSensorsNoise) {
  const Outcome o = runRlw({"sim", "teach", "--seam", "corner", "--algorithm", "tractrix", "--json"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_TRUE(json.fields().at("completed").bool_value());
  EXPECT_GT(field(json, "points"), 100.0);
  EXPECT_LT(statistic(json, "lateral_error_mm", "max"), 0.03);
  EXPECT_LT(statistic(json, "focal_error_mm", "p95"), 0.03);
  EXPECT_GT(field(json, "duration_s"), 30.0);  // point to point: slow in process time
  EXPECT_EQ(runRlw({"sim", "teach", "--seam", "line", "--algorithm", "polyfit"}).code, 2);
  EXPECT_EQ(runRlw({"sim", "teach", "--seam", "sine", "--algorithm", "spline"}).code, 2);
  EXPECT_EQ(runRlw({"sim", "teach", "--seam", "sine", "--algorithm", "polyfit", "--tool-error", "laser"}).code, 2);
}

TEST(SimWeld, CalibratesOnTheRobotWithErrorsThenWeldsTheCurvedSine) {
  // The README's main job: the tools mounted 1.5 mm and 0.5° off, found on the robot with encoder
  // offsets, then the seam tracked and welded with them (docs/tracking.md, "The emulated weld").
  const Outcome o = runRlw({"sim", "weld"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_EQ(json.fields().at("tools").string_value(), "calibrated");
  const auto& calibration = json.fields().at("calibration").struct_value();
  EXPECT_LT(statistic(calibration, "T_L_S", "sensorward_position_error_mm"), 0.05);
  EXPECT_LT(statistic(json, "laser_tool", "position_error_mm"), 0.6);  // the robot's error, carried
  const auto& weld = json.fields().at("weld").struct_value();
  EXPECT_TRUE(weld.fields().at("completed").bool_value());
  EXPECT_EQ(weld.fields().at("robot_errors").string_value(), "encoder-offsets");
  EXPECT_EQ(weld.fields().at("seam").string_value(), "curved-sine");
  EXPECT_LT(statistic(weld, "lateral_error_mm", "max"), 0.6);
  EXPECT_LT(statistic(weld, "focal_error_mm", "max"), 0.25);
  EXPECT_GT(field(weld, "length_welded_mm"), 200.0);
  EXPECT_NE(o.err.find("rlw sim weld: calibrating the laser tool"), std::string::npos);  // progress
  EXPECT_NE(o.err.find("rlw sim weld: sensor at"), std::string::npos);
  // With the nominal tools the focus is 2 mm off and the seam soon lies too far from the nominal:
  // the robot stops at the end of its buffer and the weld is reported with its error, exit 1.
  const Outcome nominal = runRlw({"sim", "weld", "--tools", "nominal"});
  EXPECT_EQ(nominal.code, 1) << nominal.err;
  const auto nominal_json = parseJson(nominal.out);
  const auto& uncalibrated = nominal_json.fields().at("weld").struct_value();
  EXPECT_FALSE(uncalibrated.fields().at("completed").bool_value());
  EXPECT_GT(statistic(uncalibrated, "focal_error_mm", "rms"), 1.5);
  EXPECT_LT(field(uncalibrated, "length_welded_mm"), 100.0);
}

}  // namespace
}  // namespace rlw::cli::test
