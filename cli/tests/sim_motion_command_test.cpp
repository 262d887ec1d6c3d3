// sim_motion_command_test.cpp — `rlw sim motion`: the summary of the thesis 6.4.4 experiments on the
// emulated robot stays within each scenario's bounds, the CSV has its exact header and one row per
// cycle, a seed repeats, and --svg plots both speeds.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "run_rlw.hpp"

namespace rlw::cli::test {
namespace {

TEST(SimMotion, CornerKeepsItsBoundsAndTracksWithinTenthsOfAMillimetre) {
  const Outcome o = runRlw({"sim", "motion", "--scenario", "corner"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_EQ(json.fields().at("scenario").string_value(), "corner");
  EXPECT_GT(field(json, "duration_s"), 2.0);
  // The bounds are reached and held to the discrete cycle's rounding (docs/motion.md, "Speed").
  EXPECT_LE(field(json, "peak_linear_speed_mm_s"), 100.0 * 1.005);
  EXPECT_GT(field(json, "peak_linear_speed_mm_s"), 99.9);
  EXPECT_LE(field(json, "peak_angular_speed_deg_s"), 60.0 * 1.005);
  EXPECT_GT(field(json, "peak_angular_speed_deg_s"), 59.9);
  EXPECT_LE(field(json, "peak_linear_acceleration_mm_s2"), 1000.0 * 1.02);
  EXPECT_LE(field(json, "peak_angular_acceleration_deg_s2"), 600.0 * 1.02);
  EXPECT_LT(field(json, "max_tracking_error_mm"), 0.4);
  EXPECT_LT(field(json, "max_tracking_error_constant_velocity_mm"), 0.05);
  EXPECT_LT(field(json, "max_tracking_error_constant_rotation_mm"), 0.08);
  EXPECT_EQ(field(json, "seed"), 1.0);
}

TEST(SimMotion, LineKeepsItsBounds) {
  const Outcome o = runRlw({"sim", "motion", "--scenario", "line"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_EQ(json.fields().at("scenario").string_value(), "line");
  EXPECT_LE(field(json, "peak_linear_speed_mm_s"), 100.0 * 1.005);
  EXPECT_GT(field(json, "peak_linear_speed_mm_s"), 99.9);
  EXPECT_LE(field(json, "peak_linear_acceleration_mm_s2"), 1000.0 * 1.02);
  EXPECT_LT(field(json, "peak_angular_speed_deg_s"), 1e-6);
  EXPECT_LT(field(json, "max_tracking_error_mm"), 0.4);
}

TEST(SimMotion, TheCsvHasItsHeaderAndOneRowPerCycleAndASeedRepeats) {
  const std::string path = ::testing::TempDir() + "rlw_sim_motion.csv";
  const Outcome a = runRlw({"sim", "motion", "--scenario", "corner", "--csv", path, "--seed", "7"});
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string csv = readFile(path);
  const std::vector<std::string> rows = lines(csv);
  ASSERT_GT(rows.size(), 2U);
  EXPECT_EQ(rows[0],
            "t_s,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,qd1_degps,qd2_degps,qd3_degps,qd4_degps,qd5_degps,"
            "qd6_degps,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,v_mmps,w_degps,qm1_deg,qm2_deg,qm3_deg,qm4_deg,"
            "qm5_deg,qm6_deg");
  const auto json = parseJson(a.out);
  const double cycles = field(json, "cycles");
  ASSERT_EQ(static_cast<double>(rows.size() - 1), cycles + 1);  // the start, then every cycle
  EXPECT_NEAR(field(json, "duration_s"), cycles * 0.004, 1e-9);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<double> values;
    std::istringstream row(rows[k]);
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    ASSERT_EQ(values.size(), 27U) << "row " << k;
    EXPECT_NEAR(values[0], static_cast<double>(k - 1) * 0.004, 1e-9);
    if (k == 1) {
      EXPECT_NEAR(values[13], 0.0, 1e-6);  // at rest on the first location, x = y = z = 0 in H
      EXPECT_TRUE(std::isnan(values[19]));  // v, w: no cycle before the first sample
      EXPECT_TRUE(std::isnan(values[20]));
      continue;
    }
    EXPECT_GE(values[19], 0.0);
    EXPECT_LE(values[19], 100.0 * 1.005);
    EXPECT_LE(values[20], 60.0 * 1.005);
  }
  // The same seed, the same numbers; another seed, other encoder noise in the measured columns.
  const Outcome b = runRlw({"sim", "motion", "--scenario", "corner", "--csv", path, "--seed", "7"});
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(b.out, a.out);
  EXPECT_EQ(readFile(path), csv);
  const Outcome c = runRlw({"sim", "motion", "--scenario", "corner", "--csv", path, "--seed", "8"});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(readFile(path), csv);
  std::remove(path.c_str());
}

TEST(SimMotion, BadCommandLinesAndUnwritableFiles) {
  EXPECT_EQ(runRlw({"sim", "motion"}).code, kExitUsage);
  const Outcome unknown = runRlw({"sim", "motion", "--scenario", "sine"});
  EXPECT_EQ(unknown.code, kExitUsage);
  EXPECT_NE(unknown.err.find("line, corner"), std::string::npos);
  EXPECT_EQ(runRlw({"sim", "motion", "--scenario", "line", "--seed", "-3"}).code, kExitUsage);
  const Outcome unwritable =
      runRlw({"sim", "motion", "--scenario", "line", "--csv", "/nonexistent/dir/x.csv"});
  EXPECT_EQ(unwritable.code, kExitFailed);
  EXPECT_NE(unwritable.err.find("cannot write"), std::string::npos);
  const Outcome help = runRlw({"sim", "motion", "--help"});
  EXPECT_EQ(help.code, kExitOk);
  EXPECT_NE(help.out.find("max_tracking_error_mm"), std::string::npos);
}

TEST(SimMotion, SvgPlotsBothSpeeds) {
  const std::string path = testing::TempDir() + "rlw_corner_speeds.svg";
  std::remove(path.c_str());
  const Outcome o = runRlw({"sim", "motion", "--scenario", "corner", "--svg", path});
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string svg = readFile(path);
  EXPECT_NE(svg.find("linear speed (mm/s)"), std::string::npos);
  EXPECT_NE(svg.find("rotational speed (deg/s)"), std::string::npos);
  std::size_t vertices = 0;
  for (std::size_t at = svg.find(" L"); at != std::string::npos; at = svg.find(" L", at + 1)) ++vertices;
  EXPECT_GT(vertices, 2U * 900U);  // one vertex per 4 ms cycle and speed
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rlw::cli::test
