// kin_commands.cpp — `rlw kin fk` and `rlw kin ik`: the nominal DGM and IGM of the RX90 and
// RX130 (sdk kinematics area; thesis 3.5.3, app. C).
#include <array>
#include <vector>

#include "batch.hpp"
#include "json_writer.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw::cli {
namespace kin_commands {

constexpr OptionSpec kRobot =
    OptionSpec::text("robot", "the robot: rx90 or rx130", checkWith<&RobotSpec::fromName>).byDefault("rx90");
constexpr OptionSpec kJoints =
    OptionSpec::joints("joints-deg", "q1,q2,q3,q4,q5,q6 in degrees; without it, one vector per line on stdin");
constexpr OptionSpec kPose = OptionSpec::pose(
    "pose-mm-deg", "x,y,z,rx,ry,rz of T_base_flange (mm, X-Y-Z Euler degrees); without it, stdin");

constexpr OptionSpec kFkOptions[] = {kRobot, kJoints};

constexpr OptionSpec kIkOptions[] = {
    kRobot,
    kPose,
    OptionSpec::joints("reference-deg", "joints that settle singularities and the q ± 360° choice of joints 4 and 6"),
    OptionSpec::flag("all", "print all 8 solutions, also those outside the joint limits"),
};

Result<RobotSpec> robotOf(const Arguments& args) {
  return RobotSpec::fromName(args.value("robot").value_or("rx90"));
}

void writePose(JsonWriter& w, const Pose& T) {
  const Eigen::Vector3d& p = T.position();
  const EulerXyz e = T.eulerXyz();
  const std::array<double, 3> position = {p.x(), p.y(), p.z()};
  const std::array<double, 3> euler = {radToDeg(e.rx), radToDeg(e.ry), radToDeg(e.rz)};
  w.key("position_mm").numbers(position);
  w.key("rxryrz_deg").numbers(euler);
}

Result<std::string> forward(const RobotSpec& robot, std::string_view joints_text) {
  const Result<std::vector<double>> deg = parseValue(kJoints, joints_text);
  if (!deg.ok()) return deg.error();
  JointVector q = jointsFromDegrees(Eigen::Map<const JointVector>(deg->data()));
  const Eigen::Matrix4d m = dgmMatrix(robot.geometry, q);
  JsonWriter w;
  w.beginObject().key("robot").value(robot.name);
  writePose(w, Pose::fromMatrix(m));
  w.key("matrix").beginArray();
  for (int r = 0; r < 4; ++r) {
    const std::array<double, 4> row = {m(r, 0), m(r, 1), m(r, 2), m(r, 3)};
    w.numbers(row);
  }
  w.endArray().endObject();
  return w.str();
}

Result<std::string> inverse(const RobotSpec& robot, std::string_view pose_text, const JointVector& reference,
                            bool all) {
  const Result<std::vector<double>> v = parseValue(kPose, pose_text);
  if (!v.ok()) return v.error();
  const std::vector<double>& x = *v;
  const Pose T_B_N = Pose::fromXyzEulerDeg(x[0], x[1], x[2], x[3], x[4], x[5]);
  const Result<IgmSolutions> sol = igmAll(robot, T_B_N, reference);
  if (!sol.ok()) return sol.error();
  JsonWriter w;
  w.beginObject().key("solutions").beginArray();
  int printed = 0;
  for (const IgmSolution& s : sol->solutions) {
    if (!all && !s.within_limits) continue;
    const JointVector deg = jointsToDegrees(s.q_rad);
    w.beginObject();
    w.key("config").value(toString(s.configuration));
    w.key("joints_deg").numbers(std::span<const double>(deg.data(), 6));
    w.key("within_limits").value(s.within_limits);
    w.endObject();
    ++printed;
  }
  w.endArray();
  w.key("singular").beginObject();
  w.key("shoulder").value(sol->singular.shoulder);
  w.key("elbow").value(sol->singular.elbow);
  w.key("wrist").value(sol->singular.wrist);
  w.endObject().endObject();
  if (printed == 0) {
    return Error::format(ErrorKind::kJointLimit,
                         "the pose is within reach but none of the 8 solutions is within the {} joint "
                         "limits (--all shows them)",
                         robot.name);
  }
  return w.str();
}

int runFk(const Arguments& args, Io& io) {
  const Result<RobotSpec> robot = robotOf(args);
  if (!robot.ok()) return reportError(io, "kin fk", robot.error());
  if (const auto joints = args.value("joints-deg")) return runSingle(io, "kin fk", forward(*robot, *joints));
  return runBatch(io, "kin fk", [&](std::string_view line) { return forward(*robot, line); });
}

int runIk(const Arguments& args, Io& io) {
  const Result<RobotSpec> robot = robotOf(args);
  if (!robot.ok()) return reportError(io, "kin ik", robot.error());
  JointVector reference = JointVector::Zero();
  if (args.has("reference-deg")) {
    const std::vector<double> deg = args.numbers("reference-deg");
    reference = jointsFromDegrees(Eigen::Map<const JointVector>(deg.data()));
  }
  const bool all = args.has("all");
  if (const auto pose = args.value("pose-mm-deg")) {
    return runSingle(io, "kin ik", inverse(*robot, *pose, reference, all));
  }
  return runBatch(io, "kin ik", [&](std::string_view line) { return inverse(*robot, line, reference, all); });
}

}  // namespace kin_commands

const Command kKinFkCommand = {
    "kin fk", "flange pose T_base_flange from joint angles (DGM)",
    "rlw kin fk [--robot rx90|rx130] [--joints-deg q1,q2,q3,q4,q5,q6]",
    "Prints {\"robot\":..,\"position_mm\":[x,y,z],\"rxryrz_deg\":[rx,ry,rz],\"matrix\":[[4 numbers] x4]}\n"
    "for the flange frame N in the base frame B (nominal model, thesis app. C.1). Without\n"
    "--joints-deg, reads one comma-separated joint vector per line from standard input.",
    kin_commands::kFkOptions, kin_commands::runFk};

const Command kKinIkCommand = {
    "kin ik", "joint solutions for a flange pose (IGM, all 8 configurations)",
    "rlw kin ik [--robot rx90|rx130] [--pose-mm-deg x,y,z,rx,ry,rz] [--all] [--reference-deg q1,..,q6]",
    "Prints {\"solutions\":[{\"config\":\"lefty-above-positive\",\"joints_deg\":[6 numbers],\n"
    "\"within_limits\":true}, ...],\"singular\":{\"shoulder\":..,\"elbow\":..,\"wrist\":..}}: the solutions\n"
    "within the joint limits, or with --all all 8 (at a singularity, the documented choice:\n"
    "docs/kinematics.md). An unreachable pose exits with 1. Without --pose-mm-deg, reads one pose\n"
    "per line from standard input.",
    kin_commands::kIkOptions, kin_commands::runIk};

}  // namespace rlw::cli
