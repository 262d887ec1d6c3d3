// seam_sensor_commands_test.cpp — `rlw seam points`, `rlw sensor measure` and `rlw demo`: seam
// files round trip, ideal measurements of a known pose, off-sheet nulls, seeds.
#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "run_rlw.hpp"

namespace rlw::cli::test {
namespace {

struct LineSeam {
  Eigen::Vector3d start;
  Eigen::Vector3d end;
  Eigen::Vector3d normal;
};

LineSeam lineSeam() {
  const Outcome o = runRlw({"seam", "points", "--seam", "line"});
  EXPECT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  const auto& points = json.fields().at("points").list_value().values();
  EXPECT_EQ(points.size(), 2);
  const auto vec = [](const google::protobuf::Value& v) {
    const std::vector<double> x = numbers(v);
    return Eigen::Vector3d(x[0], x[1], x[2]);
  };
  return {vec(points[0].struct_value().fields().at("position_mm")),
          vec(points[1].struct_value().fields().at("position_mm")),
          vec(points[0].struct_value().fields().at("normal"))};
}

// "x,y,z,rx,ry,rz" (mm, deg) of a pose.
std::string poseArg(const Pose& T) {
  const EulerXyz e = T.eulerXyz();
  return fmt::format("{},{},{},{},{},{}", T.position().x(), T.position().y(), T.position().z(),
                     radToDeg(e.rx), radToDeg(e.ry), radToDeg(e.rz));
}

// The sensor frame aligned with the line seam at its middle, moved by (dy, dz) in its own frame.
Pose alignedSensor(const LineSeam& seam, double dy_mm, double dz_mm) {
  const Eigen::Vector3d x = (seam.end - seam.start).normalized();
  const Eigen::Vector3d z = seam.normal;
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return Pose(0.5 * (seam.start + seam.end), r) * Pose::translation(0, dy_mm, dz_mm);
}

TEST(SeamPoints, EveryStandardSeamPrintsUnitNormals) {
  for (const char* name : {"line", "corner", "sine", "curved", "curved-sine"}) {
    const Outcome o = runRlw({"seam", "points", "--seam", name});
    ASSERT_EQ(o.code, 0) << name << o.err;
    const auto json = parseJson(o.out);
    const auto& points = json.fields().at("points").list_value().values();
    EXPECT_GE(points.size(), 2) << name;
    for (const auto& p : points) {
      const std::vector<double> n = numbers(p.struct_value().fields().at("normal"));
      EXPECT_NEAR(std::hypot(n[0], n[1], n[2]), 1.0, 1e-12);
    }
  }
  const Outcome bad = runRlw({"seam", "points", "--seam", "zigzag"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("line, corner, sine, curved, curved-sine"), std::string::npos) << bad.err;
}

TEST(SensorMeasure, IdealMeasurementOfAKnownOffset) {
  const LineSeam seam = lineSeam();
  // The sensor 1.5 mm to the side and 2 mm above the seam: the seam is seen at s_y = −1.5,
  // s_z = −2 and, on the diode plane, s_x = s_z tan α.
  const Outcome o = runRlw({"sensor", "measure", "--seam", "line", "--ideal", "--sensor-pose-mm-deg",
                            poseArg(alignedSensor(seam, 1.5, 2.0))});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  const auto& f = json.fields();
  EXPECT_TRUE(f.at("onsheet").bool_value());
  EXPECT_NEAR(number(f.at("sy_mm")), -1.5, 1e-9);
  EXPECT_NEAR(number(f.at("sz_mm")), -2.0, 1e-9);
  EXPECT_NEAR(number(f.at("sx_mm")), -2.0 * std::tan(degToRad(33.15)), 1e-9);
  EXPECT_NEAR(number(f.at("srx_deg")), 0.0, 1e-9);
}

TEST(SensorMeasure, OffSheetGivesNulls) {
  const LineSeam seam = lineSeam();
  const Outcome o = runRlw({"sensor", "measure", "--seam", "line", "--sensor-pose-mm-deg",
                            poseArg(alignedSensor(seam, 30.0, 0.0))});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out, "{\"onsheet\":false,\"sx_mm\":null,\"sy_mm\":null,\"sz_mm\":null,\"srx_deg\":null}\n");
}

TEST(SensorMeasure, SeamFileGivesTheSameAsTheNamedSeamAndSeedsRepeat) {
  const Outcome points = runRlw({"seam", "points", "--seam", "sine"});
  ASSERT_EQ(points.code, 0);
  const std::string path = ::testing::TempDir() + "rlw_sine_seam.json";
  std::ofstream(path) << points.out;
  const LineSeam line = lineSeam();
  const std::string pose = poseArg(alignedSensor(line, 0.0, 0.0));
  // The sine seam starts where the line does (same product frame): measure near its start.
  const Outcome a = runRlw({"sensor", "measure", "--seam", "sine", "--seed", "7", "--sensor-pose-mm-deg", pose});
  const Outcome b = runRlw({"sensor", "measure", "--seam-file", path, "--seed", "7", "--sensor-pose-mm-deg", pose});
  const Outcome c = runRlw({"sensor", "measure", "--seam-file", path, "--seed", "8", "--sensor-pose-mm-deg", pose});
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(b.code, 0);
  EXPECT_EQ(c.code, 0);
  std::remove(path.c_str());
}

TEST(SensorMeasure, NeedsExactlyOneSeamSource) {
  EXPECT_EQ(runRlw({"sensor", "measure", "--sensor-pose-mm-deg", "0,0,0,0,0,0"}).code, 2);
  const Outcome o = runRlw({"sensor", "measure", "--seam-file", "/nonexistent.json", "--sensor-pose-mm-deg", "0,0,0,0,0,0"});
  EXPECT_EQ(o.code, 1);
  EXPECT_EQ(o.err,
            "rlw sensor measure: io: --seam-file '/nonexistent.json': cannot open it: No such file or directory\n");
}

TEST(SensorMeasure, BatchModeIsOneMovingSensor) {
  const LineSeam seam = lineSeam();
  std::string input;
  for (int i = -3; i <= 3; ++i) input += poseArg(alignedSensor(seam, 0.5 * i, 0.0)) + "\n";
  const Outcome o = runRlw({"sensor", "measure", "--seam", "line", "--ideal"}, input);
  ASSERT_EQ(o.code, 0) << o.err;
  const std::vector<std::string> out = lines(o.out);
  ASSERT_EQ(out.size(), 7U);
  for (int i = -3; i <= 3; ++i) {
    EXPECT_NEAR(number(parseJson(out[static_cast<std::size_t>(i + 3)]).fields().at("sy_mm")), -0.5 * i, 1e-9);
  }
}

TEST(Demo, FollowsTheCornerSeamAndReportsRobotErrors) {
  const Outcome ideal = runRlw({"demo", "--actual-model", "nominal"});
  ASSERT_EQ(ideal.code, 0) << ideal.err;
  const auto f = parseJson(ideal.out).fields();
  EXPECT_EQ(f.at("seam").string_value(), "corner");
  EXPECT_GT(number(f.at("onsheet")), 200);
  // A perfect robot: only sensor noise and quantisation remain (table 3.1: 10 µm + steps).
  EXPECT_LT(std::abs(number(f.at("sy_mm").struct_value().fields().at("max"))), 0.03);
  const Outcome real = runRlw({"demo"});
  ASSERT_EQ(real.code, 0) << real.err;
  const auto g = parseJson(real.out).fields();
  EXPECT_GT(number(g.at("sy_mm").struct_value().fields().at("rms")), 0.1);  // encoder offsets show
  EXPECT_EQ(runRlw({"demo"}).out, real.out);  // deterministic
}

}  // namespace
}  // namespace rlw::cli::test
