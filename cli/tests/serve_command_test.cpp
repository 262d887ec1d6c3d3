// serve_command_test.cpp — `rlw serve` as a separate process on free loopback ports, stopped by its
// process id (rlw_process.hpp): the whole conformance suite passes against it, every profile, with
// the figures of the cell in process (the two runs of emulator_certificate.hpp), bit for bit
// (lockstep); SIGTERM
// brings a moving robot to rest; the command line's refusals; `rlw conformance` with server
// addresses (docs/protocol.md); a CS8 controller configuration making the served robot that
// controller (docs/adapters.md); half a minute of `rlw soak` (docs/protocol.md, "Reliability").
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "rlw/remote/remote_robot.hpp"
#include "emulator_certificate.hpp"
#include "rlw_process.hpp"

namespace rlw::cli::test {
namespace {

using namespace std::chrono_literals;

// The checks of a certificate by id: their verdict and figures.
std::map<std::string, google::protobuf::Struct> checksById(const google::protobuf::Struct& certificate) {
  std::map<std::string, google::protobuf::Struct> out;
  for (const auto& c : certificate.fields().at("checks").list_value().values()) {
    out[c.struct_value().fields().at("id").string_value()] = c.struct_value();
  }
  return out;
}

// "remote/RobotMotion.X/served" → "emulator/RobotMotion.X/rx90", and the cells' likewise:
// ".../served_with_remote" → ".../rx90_with_emulator", ".../served_thesis_with_remote" →
// ".../rx90_thesis_with_emulator".
std::string inProcessId(std::string id) {
  id.replace(0, std::string("remote/").size(), "emulator/");
  const std::size_t slash = id.rfind('/');
  std::string name = id.substr(slash + 1);
  if (name.starts_with("served")) name.replace(0, 6, "rx90");
  if (name.ends_with("_with_remote")) name.replace(name.size() - 6, 6, "emulator");
  return id.substr(0, slash + 1) + name;
}

bool isRx90Check(const std::string& id) { return id.ends_with("/rx90") || id.ends_with("rx90_with_emulator") ||
                                                 id.ends_with("/rx90_thesis_with_emulator"); }

// The served run is made beside the in-process one (emulator_certificate.hpp).
// A served run passed every check it ran, each with the verdict and every figure of the same check
// in process, to the last bit; the number of figures compared by profile.
std::map<std::string, std::size_t> expectTheFiguresOfTheCellInProcess(const ServedCertificate& served,
                                                                      Deployment deployment) {
  std::map<std::string, std::size_t> figures_of_profile;
  const Outcome& remote = served.conformance;
  EXPECT_EQ(remote.code, 0) << remote.err;
  if (remote.code != 0) return figures_of_profile;
  EXPECT_EQ(lines(remote.out).size(), 1U);  // the certificate, on standard output without --json
  const google::protobuf::Struct& remote_certificate = served.certificate;
  EXPECT_EQ(remote_certificate.fields().at("verdict").string_value(), "pass");
  EXPECT_EQ(number(remote_certificate.fields().at("not_verified")), 0.0);
  const EmulatorCertificate& local = emulatorCertificate();
  EXPECT_EQ(local.outcome.code, 0) << local.outcome.err;
  const std::map<std::string, google::protobuf::Struct> in_process = checksById(local.certificate);
  const std::map<std::string, google::protobuf::Struct> over_the_wire = checksById(remote_certificate);
  // Every check of every profile, once for the RX90, but those the run leaves off (leftOffTheWire).
  std::size_t rx90_checks = 0;
  for (const auto& [id, check] : in_process) {
    rx90_checks += isRx90Check(id) && !leftOffTheWire(deployment, check.fields().at("profile").string_value(),
                                                      check.fields().at("name").string_value());
  }
  EXPECT_GE(rx90_checks, deployment == Deployment::kWhole ? 25U : 30U);
  EXPECT_EQ(over_the_wire.size(), rx90_checks);
  for (const auto& [id, check] : over_the_wire) {
    const auto local_check = in_process.find(inProcessId(id));
    EXPECT_NE(local_check, in_process.end()) << id;
    if (local_check == in_process.end()) continue;
    const auto& a = check.fields();
    const auto& b = local_check->second.fields();
    EXPECT_EQ(a.at("verdict").string_value(), b.at("verdict").string_value()) << id;
    const auto& fa = a.at("figures").list_value().values();
    const auto& fb = b.at("figures").list_value().values();
    EXPECT_EQ(fa.size(), fb.size()) << id;
    for (int i = 0; i < std::min(fa.size(), fb.size()); ++i) {
      const auto& x = fa[i].struct_value().fields();
      const auto& y = fb[i].struct_value().fields();
      EXPECT_EQ(x.at("name").string_value(), y.at("name").string_value()) << id;
      // The certificate prints every double so that it reads back exactly: equal here is equal to
      // the last bit.
      EXPECT_EQ(number(x.at("value")), number(y.at("value"))) << id << " " << x.at("name").string_value();
      EXPECT_EQ(x.at("where").string_value(), y.at("where").string_value()) << id;
      ++figures_of_profile[a.at("profile").string_value()];
    }
  }
  std::size_t figures = 0;
  for (const char* profile : {"Robot.Motion", "Cell.Sync", "Cell.Calibration", "Cell.Tracking"}) {
    if (deployment == Deployment::kWhole && std::string_view(profile) == "Cell.Calibration") continue;
    EXPECT_GT(figures_of_profile[profile], 10U) << profile;
    std::printf("%s: %zu figures compared\n", profile, figures_of_profile[profile]);
    figures += figures_of_profile[profile];
  }
  EXPECT_GT(figures, deployment == Deployment::kWhole ? 120U : 160U);
  return figures_of_profile;
}

TEST(Serve, TheWholeSuitePassesAgainstAServedCellWithTheFiguresOfTheCellInProcess) {
  const ServedCertificate& served = servedCertificate();
  ASSERT_TRUE(served.serving) << served.server_err;
  expectTheFiguresOfTheCellInProcess(served, Deployment::kWhole);
  const Outcome& remote = served.conformance;
  ASSERT_EQ(remote.code, 0) << remote.err;
  const auto& adapter = served.certificate.fields().at("adapters").list_value().values(0).struct_value().fields();
  EXPECT_EQ(adapter.at("name").string_value(), "remote");
  EXPECT_EQ(adapter.at("reported_name").string_value(), "emulator");
  EXPECT_NE(remote.err.find("PASS remote/RobotMotion.EmergencyStopDecelerates/served"), std::string::npos) << remote.err;

  EXPECT_EQ(served.server_exit, 0) << served.server_err;
  const std::string& err = served.server_err;
  EXPECT_NE(err.find("hello from 'rlw conformance', protocol 1.2"), std::string::npos);
  EXPECT_NE(err.find("owns the robot"), std::string::npos);
  EXPECT_NE(err.find("made a fresh cell"), std::string::npos);
  EXPECT_NE(err.find("stopping: bringing the robot to rest"), std::string::npos) << err.substr(err.size() - 500);
  const google::protobuf::Struct summary = parseJson(served.server_out);
  EXPECT_GE(field(summary, "connections"), 40.0);  // a robot connection per check, a sensor one per cell check
  EXPECT_EQ(field(summary, "protocol_errors"), 0.0);
}

// The cell in two processes (docs/emulator.md, "A cell in two processes"): the robot
// controller's half and the sensor PC's half, every trigger a UDP datagram between them, the world
// a step per sleep of the robot's half; every profile passes against the two with the figures of
// the cell in process, bit for bit, no trigger missing, and both halves stop cleanly.
TEST(Serve, TheWholeSuitePassesAgainstTheCellInTwoProcessesWithTheFiguresOfTheCellInProcess) {
  const CertificateRuns& runs = certificateRuns();
  ASSERT_TRUE(runs.split.serving) << runs.split.server_err << runs.sensor_pc_err;
  const std::map<std::string, std::size_t> figures =
      expectTheFiguresOfTheCellInProcess(runs.split, Deployment::kTwoProcesses);
  EXPECT_GE(figures.count("Cell.Calibration") == 0 ? 0 : figures.at("Cell.Calibration"), 40U);

  EXPECT_EQ(runs.split.server_exit, 0) << runs.split.server_err;
  EXPECT_EQ(runs.sensor_pc_exit, 0) << runs.sensor_pc_err;
  const google::protobuf::Struct robot = parseJson(runs.split.server_out);
  const google::protobuf::Struct sensor_pc = parseJson(runs.sensor_pc_out);
  EXPECT_EQ(robot.fields().at("half").string_value(), "robot");
  EXPECT_EQ(sensor_pc.fields().at("half").string_value(), "sensor-pc");
  EXPECT_EQ(field(robot, "world_steps_failed"), 0.0);
  EXPECT_GT(field(robot, "triggers_sent"), 5000.0);
  EXPECT_EQ(field(sensor_pc, "triggers_received"), field(robot, "triggers_sent"));
  EXPECT_EQ(field(sensor_pc, "triggers_missing"), 0.0);
  EXPECT_EQ(field(robot, "protocol_errors"), 0.0);
  EXPECT_EQ(field(sensor_pc, "protocol_errors"), 0.0);
  EXPECT_NE(runs.sensor_pc_err.find("hello from 'rlw serve --robot-only', protocol 1.2"), std::string::npos);
  EXPECT_NE(runs.sensor_pc_err.find("made a fresh cell"), std::string::npos);
}

// The robot's half makes the sensor PC's half a fresh cell and checks it is the same cell: one of
// another seed is refused naming both (a command-line mistake: exit 2), a sensor PC's half that is
// not there is an error of the link (exit 1), and neither leaves a half serving.
TEST(Serve, TheRobotsHalfRefusesASensorPcsHalfOfAnotherCell) {
  ServeProcess sensor_pc({"--cell", "emulator", "--sensor-only", "--time", "lockstep", "--seed", "1", "--sensor-port",
                          "0", "--world-port", "0", "--trigger-port", "0"});
  const int world_port = sensor_pc.servingPort("world port ");
  const int trigger_port = sensor_pc.servingPort("trigger port ");
  ASSERT_GT(world_port, 0) << sensor_pc.err();
  const std::vector<std::string> robot_half = {"serve", "--cell", "emulator", "--robot-only", "--time", "lockstep",
                                               "--robot-port", "0", "--trigger-udp",
                                               "127.0.0.1:" + std::to_string(trigger_port), "--world"};
  std::vector<std::string> other_seed = robot_half;
  other_seed.insert(other_seed.end(), {"tcp://127.0.0.1:" + std::to_string(world_port), "--seed", "2"});
  const Outcome refused = runRlw(other_seed);
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("rx90 seed 2"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("rx90 seed 1"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("start both halves with the same --arm, --seed"), std::string::npos) << refused.err;
  EXPECT_EQ(sensor_pc.terminate(), 0) << sensor_pc.err();
  std::vector<std::string> gone = robot_half;
  gone.push_back("tcp://127.0.0.1:" + std::to_string(world_port));
  const Outcome nobody = runRlw(gone);
  EXPECT_EQ(nobody.code, 1) << nobody.err;
  EXPECT_NE(nobody.err.find("127.0.0.1:" + std::to_string(world_port)), std::string::npos) << nobody.err;
}

// A sensor PC's half that goes away: the robot's half says so once, goes on (a controller does not
// stop for its sensor PC), counts every world step that failed and still stops cleanly.
TEST(Serve, TheRobotsHalfOutlivesItsSensorPcAndSaysSo) {
  ServeProcess sensor_pc({"--cell", "emulator", "--sensor-only", "--time", "realtime", "--sensor-port", "0",
                          "--world-port", "0", "--trigger-port", "0"});
  const int world_port = sensor_pc.servingPort("world port ");
  const int trigger_port = sensor_pc.servingPort("trigger port ");
  ASSERT_GT(world_port, 0) << sensor_pc.err();
  ServeProcess robot({"--cell", "emulator", "--robot-only", "--time", "realtime", "--robot-port", "0", "--world",
                      "tcp://127.0.0.1:" + std::to_string(world_port), "--trigger-udp",
                      "127.0.0.1:" + std::to_string(trigger_port)});
  ASSERT_GT(robot.servingPort("on robot port "), 0) << robot.err();
  std::this_thread::sleep_for(100ms);  // real time: a world step every cycle
  EXPECT_EQ(sensor_pc.terminate(), 0) << sensor_pc.err();
  ASSERT_TRUE(robot.waitForErr("the sensor PC's half does not follow the world")) << robot.err();
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(robot.terminate(), 0) << robot.err();
  const std::string err = robot.err();
  const std::size_t first = err.find("does not follow the world");
  EXPECT_EQ(err.find("does not follow the world", first + 1), std::string::npos) << "said once: " << err;
  const google::protobuf::Struct summary = parseJson(robot.out());
  EXPECT_GT(field(summary, "world_steps_failed"), 5.0);
  EXPECT_NE(summary.fields().at("world_error").string_value().find("disconnected"), std::string::npos)
      << robot.out();
}

TEST(Serve, SigtermBringsAMovingRobotToRestBeforeTheServerStops) {
  ServeProcess server({"--cell", "emulator", "--robot-port", "0", "--sensor-port", "0", "--time", "realtime"});
  ASSERT_TRUE(server.waitUntilServing()) << server.err();
  Result<std::unique_ptr<remote::RemoteRobot>> robot = remote::RemoteRobot::connect(server.address(server.robot_port));
  ASSERT_TRUE(robot.ok()) << robot.error().describe();
  ASSERT_TRUE((*robot)->enablePower().ok());
  JointVector target = *(*robot)->here();
  target[0] += 1.0;
  ASSERT_TRUE((*robot)->moveJ(target, JointMotion{0.2, 0.2}).ok());
  std::this_thread::sleep_for(200ms);
  ASSERT_TRUE((*robot)->status()->moving);
  EXPECT_EQ(server.terminate(), 0) << server.err();
  const std::string err = server.err();
  EXPECT_NE(err.find("signal 15 received"), std::string::npos) << err;
  EXPECT_NE(err.find("the robot is at rest"), std::string::npos) << err;
  EXPECT_NE(err.find("power off"), std::string::npos) << err;
  const Result<RobotStatus> after = (*robot)->status();
  ASSERT_FALSE(after.ok());
  EXPECT_EQ(after.error().kind(), ErrorKind::kDisconnected);
}

TEST(Serve, WrongCommandLinesAreUsageErrors) {
  EXPECT_EQ(runRlw({"serve"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "cs8"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--time", "sometimes"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--robot-port", "70000"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--robot-port", "4100", "--sensor-port", "4100"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--robot-port", "-1"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--sensor-port", "20x"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--arm", "kr16"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--listen", "127.0.0.1:4000"}).code, 2);
  // The cell in two processes: one half at a time, each with what it needs and nothing of the other's.
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--robot-only", "--sensor-only"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--robot-only"}).code, 2);  // no --world
  const Outcome no_trigger = runRlw({"serve", "--cell", "emulator", "--robot-only", "--world", "tcp://127.0.0.1:1"});
  EXPECT_EQ(no_trigger.code, 2);
  EXPECT_NE(no_trigger.err.find("--trigger-udp HOST:PORT"), std::string::npos) << no_trigger.err;
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--world", "tcp://127.0.0.1:1"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--robot-only", "--world", "tcp://127.0.0.1:1", "--trigger-udp",
                    "127.0.0.1:2", "--sensor-port", "0"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--sensor-only", "--robot-port", "0"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--world-port", "0"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--trigger-port", "0"}).code, 2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--sensor-only", "--tls-cert", "/etc/hostname", "--tls-key",
                    "/etc/hostname"}).code,
            2);
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--sensor-only", "--sensor-port", "4100", "--world-port", "4100"}).code,
            2);
  const Outcome heartbeat = runRlw({"serve", "--cell", "emulator", "--heartbeat-ms", "1"});
  EXPECT_EQ(heartbeat.code, 2);
  EXPECT_NE(heartbeat.err.find("[10, 600000] ms"), std::string::npos) << heartbeat.err;
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--tls-cert", "/etc/hostname"}).code, 2);  // no --tls-key
  EXPECT_EQ(runRlw({"serve", "--cell", "emulator", "--token-file", "/nonexistent/token"}).code, 1);  // kIo
  const Outcome beyond = runRlw({"serve", "--cell", "emulator", "--listen", "0.0.0.0", "--robot-port", "0"});
  EXPECT_EQ(beyond.code, 2);
  EXPECT_NE(beyond.err.find("a token is needed"), std::string::npos) << beyond.err;
  const std::string token = testing::TempDir() + "rlw_short_token";
  {
    std::ofstream(token) << "short\n";
  }
  const Outcome short_token = runRlw({"serve", "--cell", "emulator", "--token-file", token});
  EXPECT_EQ(short_token.code, 2);
  EXPECT_NE(short_token.err.find("at least 16"), std::string::npos) << short_token.err;
  std::remove(token.c_str());
}

TEST(Serve, ConformanceNamesAServedCellByItsAddresses) {
  const Outcome named = runRlw({"conformance", "--robot", "remote"});
  EXPECT_EQ(named.code, 2);
  EXPECT_NE(named.err.find("tcp://HOST:PORT"), std::string::npos) << named.err;
  EXPECT_EQ(runRlw({"conformance", "--robot", "emulator", "--sensor", "tcp://127.0.0.1:2000"}).code, 2);
  EXPECT_EQ(runRlw({"conformance", "--robot", "tcp://127.0.0.1:4000,tcp://127.0.0.1:4001"}).code, 2);
  EXPECT_EQ(runRlw({"conformance", "--robot", "tcp://127.0.0.1:99999"}).code, 2);
  // Nothing listens on port 1: every check fails with the reason, none passes silently.
  const Outcome nobody = runRlw({"conformance", "--robot", "tcp://127.0.0.1:1", "--profile", "Robot.Motion"});
  EXPECT_EQ(nobody.code, 1);
  EXPECT_NE(nobody.err.find("nothing listens at tcp://127.0.0.1:1"), std::string::npos) << nobody.err;
}

TEST(Serve, AControllerConfigurationMakesTheServedRobotThatController) {
  const std::string path = testing::TempDir() + "rlw_serve_cs8.json";
  std::ofstream(path) << R"({"arm_model": "rx130", "trajectory_capacity": 64,
    "joint_ranges": {"min_deg": [-100, -137.5, -142.5, -270, -105, -270], "max_deg": [100, 137.5, 142.5, 270, 120, 270]}})";
  ServeProcess server({"--cell", "emulator", "--controller-config", path, "--robot-port", "0", "--sensor-port", "0",
                       "--time", "lockstep"});
  ASSERT_TRUE(server.waitUntilServing()) << server.err();
  EXPECT_NE(server.err().find("serving the emulated rx130"), std::string::npos) << server.err();
  Result<std::unique_ptr<remote::RemoteRobot>> robot = remote::RemoteRobot::connect(server.address(server.robot_port));
  ASSERT_TRUE(robot.ok()) << robot.error().describe();
  const RobotInfo info = *(*robot)->info();
  EXPECT_EQ(info.spec.name, "rx130");
  EXPECT_EQ(info.trajectory_capacity, 64U);
  EXPECT_NEAR(info.spec.limits.max_rad[0], degToRad(100.0), 1e-12);
  ASSERT_TRUE((*robot)->enablePower().ok());
  JointVector target = *(*robot)->here();
  target[0] = degToRad(120.0);  // inside the RX130's ±160°, outside this controller's ±100°
  const Status refused = (*robot)->moveJ(target, JointMotion{});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kJointLimit) << refused.error().describe();
  robot->reset();
  EXPECT_EQ(server.terminate(), 0) << server.err();
  // The options the file replaces conflict with it; a file that does not validate names its field.
  const Outcome both = runRlw({"serve", "--cell", "emulator", "--controller-config", path, "--arm", "rx90"});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--controller-config and --arm conflict"), std::string::npos) << both.err;
  std::ofstream(path) << R"({"arm_model": "rx60"})";
  const Outcome bad = runRlw({"serve", "--cell", "emulator", "--controller-config", path});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("arm_model is 'rx60'; allowed: rx90, rx130"), std::string::npos) << bad.err;
  std::remove(path.c_str());
}

// The soak, short (the release build runs the full 10 minutes as the ctest rlw_soak): 30 simulated
// seconds of trajectory streaming over loopback under faults from a seed, nothing lost or mispaired.
TEST(Serve, ASoakOfHalfAMinuteUnderFaultsLosesNothingAndMispairsNothing) {
  const Outcome o = runRlw({"soak", "--simulated-s", "30", "--seed", "3"});
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  const google::protobuf::Struct r = parseJson(o.out);
  const auto n = [&](const char* key) { return r.fields().at(key).number_value(); };
  EXPECT_TRUE(r.fields().at("passed").bool_value());
  EXPECT_GE(n("cycles"), 7500.0);
  EXPECT_EQ(n("cycle_gaps"), 0.0);
  EXPECT_EQ(n("samples_dropped"), 0.0);
  EXPECT_GT(n("locations_accepted"), 500.0);
  EXPECT_EQ(n("locations_passed"), n("locations_accepted"));
  EXPECT_GE(n("owner_drops") + n("ownership_releases"), 1.0);
  EXPECT_GE(n("bad_frame_clients"), 5.0);
  EXPECT_EQ(n("protocol_errors"), n("bad_frame_clients"));
  EXPECT_GT(n("slow_reader_lost_counted"), 0.0);
  EXPECT_GT(n("placed"), 5000.0);
  EXPECT_EQ(n("mispaired"), 0.0);
  EXPECT_GT(n("sensor_results_lost"), 10.0);
  EXPECT_GE(n("results_missing"), n("sensor_results_lost"));
  EXPECT_EQ(r.fields().at("failures").list_value().values_size(), 0);
}

}  // namespace
}  // namespace rlw::cli::test
