// sim_calibrate_command_test.cpp — `rlw sim calibrate`: each procedure's output shape and its error
// against the emulator's truth within the bounds of issue 11 (laser tool 0.05 mm and 0.05°, sensor
// tool 0.02 mm, combined 0.1 mm), progress on standard error, robot errors moving the sensor tool
// and not the combined result, the poses of --dump-poses solving AX = XB, the PNG files of
// --save-images, a seed repeating; options that do not fit the procedure, bad values and
// unwritable outputs as one-line errors with nothing written.
#include <unistd.h>

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "run_rlw.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw::cli::test {
namespace {

Outcome calibrate(const std::vector<std::string>& options) {
  std::vector<std::string> args = {"sim", "calibrate"};
  args.insert(args.end(), options.begin(), options.end());
  return runRlw(args);
}

google::protobuf::Struct calibrated(const std::vector<std::string>& options) {
  const Outcome o = calibrate(options);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(lines(o.out).size(), 1U) << o.out;
  return parseJson(o.out);
}

std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Eigen::Matrix4d matrixOf(const google::protobuf::Value& rows) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  EXPECT_EQ(rows.list_value().values_size(), 4);
  for (int r = 0; r < 4 && r < rows.list_value().values_size(); ++r) {
    const std::vector<double> row = numbers(rows.list_value().values(r));
    EXPECT_EQ(row.size(), 4U);
    for (int c = 0; c < 4 && c < static_cast<int>(row.size()); ++c) m(r, c) = row[static_cast<std::size_t>(c)];
  }
  return m;
}

Pose poseOfMmDeg(const std::vector<double>& v) {
  EXPECT_EQ(v.size(), 6U);
  if (v.size() != 6U) return Pose::identity();
  return Pose::fromXyzEulerDeg(v[0], v[1], v[2], v[3], v[4], v[5]);
}

std::string scratchDir(const std::string& name) {
  // The process id in the name: another checkout's tests may run beside these on the same machine.
  const std::string dir = testing::TempDir() + "rlw_calibrate_" + std::to_string(::getpid()) + "_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SimCalibrate, LaserToolFindsTheMountedToolWithinIssue11sBounds) {
  const Outcome o = calibrate({"--procedure", "laser-tool", "--json"});
  ASSERT_EQ(o.code, 0) << o.err;
  // The fields the issue names, in its order.
  std::size_t at = 0;
  for (const std::string k : {"procedure", "estimate_mm_deg", "truth_mm_deg", "position_error_mm",
                              "rotation_error_deg", "iterations", "converged"}) {
    const std::size_t found = o.out.find("\"" + k + "\":", at);
    ASSERT_NE(found, std::string::npos) << k << " in " << o.out;
    at = found;
  }
  const auto json = parseJson(o.out);
  EXPECT_EQ(json.fields().at("procedure").string_value(), "laser-tool");
  EXPECT_EQ(json.fields().at("transform").string_value(), "T_N_L");
  EXPECT_TRUE(json.fields().at("converged").bool_value());
  EXPECT_LT(field(json, "position_error_mm"), 0.05);
  EXPECT_LT(field(json, "rotation_error_deg"), 0.05);
  // The distance printed is the distance between the two poses printed.
  const Pose estimate = poseOfMmDeg(numbers(json.fields().at("estimate_mm_deg")));
  const Pose truth = poseOfMmDeg(numbers(json.fields().at("truth_mm_deg")));
  EXPECT_NEAR(estimate.distanceTo(truth), field(json, "position_error_mm"), 1e-9);
  // The mounting is 1.5 mm and 0.5° off the nominal: the calibration had that to find.
  const Pose nominal = poseOfMmDeg(numbers(json.fields().at("nominal_mm_deg")));
  EXPECT_GT(nominal.distanceTo(truth), 1.0);
  // Every iteration of every step, on standard output and as progress on standard error.
  const auto& iterations = json.fields().at("iterations").list_value().values();
  ASSERT_GE(iterations.size(), 4);
  EXPECT_EQ(iterations[0].struct_value().fields().at("step").string_value(), "orientation");
  EXPECT_NEAR(iterations[0].struct_value().fields().at("correction_deg").number_value(), 0.5, 0.05);
  EXPECT_EQ(countOf(o.err, "rlw sim calibrate: "), static_cast<std::size_t>(iterations.size())) << o.err;
  EXPECT_NE(o.err.find("rlw sim calibrate: position 1: correction 1.5"), std::string::npos) << o.err;
  EXPECT_NEAR(field(json, "focal_offset_mm"), 0.8, 0.05);  // the mounting's d
  EXPECT_GT(field(json, "images"), 10.0);
  EXPECT_GT(field(json, "simulated_s"), 1.0);
}

TEST(SimCalibrate, SensorToolFindsThePositionAndTheFullSolverTheRotation) {
  const auto thesis = calibrated({"--procedure", "sensor-tool"});
  EXPECT_EQ(thesis.fields().at("solver").string_value(), "translation");
  EXPECT_LT(field(thesis, "position_error_mm"), 0.02);
  // The thesis keeps the nominal rotation: the mounting's 0.5° stays.
  EXPECT_NEAR(field(thesis, "rotation_error_deg"), 0.5, 1e-6);
  const auto full = calibrated({"--procedure", "sensor-tool", "--solver", "full"});
  EXPECT_LT(field(full, "position_error_mm"), 0.05);
  EXPECT_LT(field(full, "rotation_error_deg"), 0.25);
}

TEST(SimCalibrate, RobotErrorsMoveTheSensorToolButNotTheCombinedResult) {
  const auto nominal = calibrated({"--procedure", "sensor-tool"});
  const auto offsets = calibrated({"--procedure", "sensor-tool", "--robot-errors", "encoder-offsets"});
  EXPECT_EQ(offsets.fields().at("robot_errors").string_value(), "encoder-offsets");
  // Tenths of a millimetre (thesis table 4.4), ten times the noise-only error.
  EXPECT_GT(field(offsets, "position_error_mm"), 0.1);
  EXPECT_GT(field(offsets, "position_error_mm"), 5.0 * field(nominal, "position_error_mm"));
  // The combined transform, end to end: the laser tool calibrated on the same robot first. That
  // one is off by tenths (its camera rotation carries the robot's error), T_L_S much less.
  const auto combined = calibrated({"--procedure", "combined", "--robot-errors", "encoder-offsets"});
  EXPECT_EQ(combined.fields().at("transform").string_value(), "T_L_S");
  const auto& laser = combined.fields().at("laser_tool").struct_value();
  EXPECT_TRUE(laser.fields().at("converged").bool_value());
  EXPECT_GT(field(laser, "position_error_mm"), 0.2);
  EXPECT_LT(field(combined, "position_error_mm"), 0.5 * field(laser, "position_error_mm"));
  EXPECT_LT(field(combined, "position_error_mm"), 0.2);
  // In the sensor-ward laser frame (thesis 3.4) the robot's turn of the laser tool's x axis is gone.
  EXPECT_LT(field(combined, "sensorward_position_error_mm"), 0.05);
  EXPECT_LT(field(combined, "sensorward_position_error_mm"), 0.5 * field(combined, "position_error_mm"));
}

TEST(SimCalibrate, TheObjectsPlaceMovesTheResultOfARobotWithErrors) {
  const auto first = calibrated({"--procedure", "sensor-tool", "--robot-errors", "arm-lengths"});
  const auto third =
      calibrated({"--procedure", "sensor-tool", "--robot-errors", "arm-lengths", "--object-place", "3"});
  EXPECT_EQ(third.fields().at("object_place").string_value(), "3");
  const Pose a = poseOfMmDeg(numbers(first.fields().at("estimate_mm_deg")));
  const Pose b = poseOfMmDeg(numbers(third.fields().at("estimate_mm_deg")));
  EXPECT_GT(a.distanceTo(b), 0.05);  // the noise alone moves it by about 0.01 mm
}

TEST(SimCalibrate, TheDumpedPosesSolveAxEqualsXb) {
  const std::string dir = scratchDir("poses");
  const std::string path = dir + "/poses.json";
  const auto json = calibrated({"--procedure", "sensor-tool", "--solver", "full", "--dump-poses", path});
  const auto poses = parseJson(readFile(path));
  const auto& list = poses.fields().at("poses").list_value().values();
  ASSERT_EQ(list.size(), 13);  // the thesis' 13 poses (4.3.4)
  // With X the estimate, every pose puts the object at the same place in the base frame:
  // T_B_E = T_B_N · X · T_S_E, within the sensor's noise.
  const Pose X = poseOfMmDeg(numbers(json.fields().at("estimate_mm_deg")));
  const Pose first = Pose::fromMatrix(matrixOf(list[0].struct_value().fields().at("T_base_flange"))) * X *
                     Pose::fromMatrix(matrixOf(list[0].struct_value().fields().at("T_sensor_object")));
  for (const auto& p : list) {
    const Pose T_B_E = Pose::fromMatrix(matrixOf(p.struct_value().fields().at("T_base_flange"))) * X *
                       Pose::fromMatrix(matrixOf(p.struct_value().fields().at("T_sensor_object")));
    EXPECT_LT(T_B_E.distanceTo(first), 0.06);
    EXPECT_LT(T_B_E.angleTo(first), degToRad(0.15));
  }
  // With the nominal tool instead of the estimate the object is seen moving (the tool is 1.5 mm off).
  const Pose nominal = poseOfMmDeg(numbers(json.fields().at("nominal_mm_deg")));
  double largest_mm = 0.0;
  const Pose first_nominal = Pose::fromMatrix(matrixOf(list[0].struct_value().fields().at("T_base_flange"))) *
                             nominal * Pose::fromMatrix(matrixOf(list[0].struct_value().fields().at("T_sensor_object")));
  for (const auto& p : list) {
    const Pose T_B_E = Pose::fromMatrix(matrixOf(p.struct_value().fields().at("T_base_flange"))) * nominal *
                       Pose::fromMatrix(matrixOf(p.struct_value().fields().at("T_sensor_object")));
    largest_mm = std::max(largest_mm, T_B_E.distanceTo(first_nominal));
  }
  EXPECT_GT(largest_mm, 0.15);
}

TEST(SimCalibrate, SavesTheImagesAndTheStagesAsPng) {
  const std::string dir = scratchDir("images");
  const auto json = calibrated({"--procedure", "combined", "--save-images", dir});
  std::size_t files = 0;
  std::size_t stages = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(entry.path().extension(), ".png") << name;
    EXPECT_EQ(readFile(entry.path().string()).rfind("\x89PNG\r\n\x1a\n", 0), 0U) << name;
    for (const char* stage : {"-thresholded.png", "-eroded.png", "-dilated.png", "-skeleton.png"}) {
      if (name.find(stage) != std::string::npos) ++stages;
    }
  }
  EXPECT_EQ(static_cast<double>(files), field(json, "images_saved"));
  // Every camera image is there, and four stages of each of the combined procedure's images.
  EXPECT_GE(static_cast<double>(files), field(json, "images"));
  EXPECT_GE(stages, 4U * 5U);
  std::filesystem::remove_all(dir);
}

TEST(SimCalibrate, ASeedRepeatsAndAnotherSeedMovesTheResult) {
  const Outcome a = calibrate({"--procedure", "sensor-tool", "--seed", "7"});
  const Outcome b = calibrate({"--procedure", "sensor-tool", "--seed", "7"});
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const Outcome c = calibrate({"--procedure", "sensor-tool", "--seed", "8"});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(parseJson(a.out).fields().at("estimate_mm_deg").DebugString(),
            parseJson(c.out).fields().at("estimate_mm_deg").DebugString());
}

TEST(SimCalibrate, OptionsThatDoNotFitTheProcedureAreUsageErrors) {
  const std::string dir = scratchDir("refused");
  const std::string poses = dir + "/poses.json";
  struct Case {
    std::vector<std::string> options;
    std::string message;
  };
  const Case cases[] = {
      {{}, "--procedure"},
      {{"--procedure", "hand-eye"}, "laser-tool"},
      {{"--procedure", ""}, "--procedure"},
      {{"--procedure", "laser-tool", "--robot-errors", "nominal"}, "none, encoder-offsets, arm-lengths or link-angles"},
      {{"--procedure", "laser-tool", "--robot-errors", "bent"}, "none, encoder-offsets"},
      {{"--procedure", "sensor-tool", "--solver", "magic"}, "translation"},
      {{"--procedure", "laser-tool", "--solver", "full"}, "--solver applies to --procedure sensor-tool only"},
      {{"--procedure", "combined", "--object-place", "2"}, "--object-place applies to --procedure sensor-tool only"},
      {{"--procedure", "combined", "--dump-poses", poses}, "--dump-poses applies to --procedure sensor-tool only"},
      {{"--procedure", "sensor-tool", "--object-place", "4"}, "1, 2 or 3"},
      {{"--procedure", "sensor-tool", "--object-place", "1.5"}, "1, 2 or 3"},
      {{"--procedure", "sensor-tool", "--save-images", dir}, "takes no camera images"},
      {{"--procedure", "sensor-tool", "--seed", "-1"}, "--seed"},
      {{"--procedure", "sensor-tool", "--seed", "18446744073709551616"}, "--seed"},
      {{"--procedure", "sensor-tool", "--procedure", "combined"}, "--procedure"},
      {{"--procedure", "sensor-tool", "--frequency", "3"}, "--frequency"},
      {{"--procedure", "laser-tool\x1b[2J"}, "\\x1b"},
  };
  for (const Case& c : cases) {
    const Outcome o = calibrate(c.options);
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
    EXPECT_EQ(lines(o.err).size(), 1U) << o.err;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << o.err;
  }
  // Nothing was written.
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(SimCalibrate, OutputsThatCannotBeWrittenFailBeforeOrWithoutHarm) {
  const std::string dir = scratchDir("unwritable");
  const std::string file = dir + "/a-file";
  { std::FILE* f = std::fopen(file.c_str(), "w"); ASSERT_NE(f, nullptr); std::fclose(f); }
  // --save-images: a directory that is not there, or a file.
  const Outcome missing = calibrate({"--procedure", "laser-tool", "--save-images", dir + "/none"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_TRUE(missing.out.empty());
  EXPECT_NE(missing.err.find("--save-images"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("No such file or directory"), std::string::npos) << missing.err;
  const Outcome not_dir = calibrate({"--procedure", "laser-tool", "--save-images", file});
  EXPECT_EQ(not_dir.code, 1);
  EXPECT_NE(not_dir.err.find("not a directory"), std::string::npos) << not_dir.err;
  // --dump-poses: a directory, a directory that is not there, a full disk.
  const Outcome to_dir = calibrate({"--procedure", "sensor-tool", "--dump-poses", dir});
  EXPECT_EQ(to_dir.code, 1) << to_dir.err;
  EXPECT_TRUE(to_dir.out.empty());
  const Outcome to_nowhere = calibrate({"--procedure", "sensor-tool", "--dump-poses", dir + "/none/poses.json"});
  EXPECT_EQ(to_nowhere.code, 1) << to_nowhere.err;
  const Outcome full = calibrate({"--procedure", "sensor-tool", "--dump-poses", "/dev/full"});
  EXPECT_EQ(full.code, 1) << full.err;
  EXPECT_TRUE(full.out.empty()) << full.out;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  // The directory holds only the file it held.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1U);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rlw::cli::test
