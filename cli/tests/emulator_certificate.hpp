// emulator_certificate.hpp — the one in-process conformance run of the tool's tests: every
// profile against the emulator, `rlw conformance --robot emulator --sensor emulator --json F
// --junit F --html F`, made the first time a test of this process asks for it and kept for the
// others; and beside it, at the same time, two runs over the wire, each of its processes its own
// (a served run's client and servers take turns, so the in-process run has a core meanwhile):
// the cell served whole (`rlw serve --cell emulator --time lockstep`) and the cell in two
// processes (`rlw serve --sensor-only`, `rlw serve --robot-only` driving it, the trigger a UDP
// datagram between them), each certified by `rlw conformance --robot tcp://… --sensor tcp://…
// --check …` with what leftOffTheWire does not leave off. Conformance.* read the in-process
// certificate, summary, JUnit XML and HTML report; Serve.TheWholeSuite… compare the served runs'
// figures with it. ctest runs those tests in one process of their own (cli/tests/CMakeLists.txt,
// rlw_tool_conformance_tests), so that the suites run once in process and once per deployment over
// the wire per build; a test that lands in another process still gets the runs, made there.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "rlw/conformance/profile.hpp"
#include "rlw/conformance/runner.hpp"
#include "rlw_process.hpp"
#include "run_rlw.hpp"

namespace rlw::cli::test {

struct EmulatorCertificate {
  Outcome outcome;  ///< exit code, standard output (empty: the certificate went to the file), the summary
  std::string json;  ///< the certificate file's text
  std::string junit;
  std::string html;
  google::protobuf::Struct certificate;
};

/// The served run: the server's and the client's outcomes.
struct ServedCertificate {
  bool serving = false;  ///< the server said where it listens
  Outcome conformance;   ///< the `rlw conformance` against it: exit code, the certificate (stdout), the summary
  google::protobuf::Struct certificate;
  int server_exit = -1;  ///< after SIGTERM
  std::string server_err;  ///< its log
  std::string server_out;  ///< its summary
};

struct CertificateRuns {
  EmulatorCertificate local;
  ServedCertificate served;  ///< the cell served whole: `rlw serve --cell emulator`
  /// The cell in two processes: `--sensor-only` and `--robot-only` (its server_* are the robot's
  /// half's; the sensor PC's half's below).
  ServedCertificate split;
  int sensor_pc_exit = -1;
  std::string sensor_pc_err;
  std::string sensor_pc_out;
};

inline EmulatorCertificate makeEmulatorCertificate() {
    EmulatorCertificate r;
    const std::string stem = testing::TempDir() + "rlw_emulator_certificate_" + std::to_string(::getpid());
    const std::string json = stem + ".json";
    const std::string junit = stem + ".xml";
    const std::string html = stem + ".html";
    r.outcome = runRlw({"conformance", "--robot", "emulator", "--sensor", "emulator", "--json", json,
                        "--junit", junit, "--html", html});
    r.json = readFile(json);
    r.junit = readFile(junit);
    r.html = readFile(html);
    for (const std::string& path : {json, junit, html}) std::remove(path.c_str());
    if (!r.json.empty()) r.certificate = parseJson(r.json);
    return r;
}

/// Which served run: the cell served whole, or in two processes.
enum class Deployment { kWhole, kTwoProcesses };

/// What a served run leaves off. Both: Cell.Calibration's Repeats checks, the same three
/// procedures on ten seeds each — 30 of the profile's 36 runs, and over the wire most of its time
/// (93 s against 29 s in process in the sanitizer build, where CI runs these tests); their way over
/// the wire is that of the procedures' own checks, which the runs have. The cell served whole:
/// Cell.Calibration altogether — its way over the wire (the robot port, its camera, the sensor
/// port) is the same in both deployments, and the run in two processes has it.
inline bool leftOffTheWire(Deployment deployment, std::string_view profile, std::string_view check) {
  if (profile != "Cell.Calibration") return false;
  return deployment == Deployment::kWhole || check.ends_with("Repeats");
}

/// Every check of every profile but those, for `--check`.
inline std::string servedChecks(Deployment deployment) {
  std::string out;
  for (const conformance::Profile& p : conformance::profiles()) {
    for (const std::string& c : conformance::registeredChecks(p)) {
      if (leftOffTheWire(deployment, p.name, c)) continue;
      if (!out.empty()) out += ",";
      out += c;
    }
  }
  return out;
}

/// `rlw conformance` against a served cell's robot and sensor ports, with every check the
/// deployment's run does not leave off.
inline std::unique_ptr<RlwProcess> servedConformance(Deployment deployment, int robot_port, int sensor_port) {
  const auto address = [](int port) { return "tcp://127.0.0.1:" + std::to_string(port); };
  return std::make_unique<RlwProcess>("conformance",
                                      std::vector<std::string>{"--robot", address(robot_port), "--sensor",
                                                               address(sensor_port), "--check",
                                                               servedChecks(deployment)});
}

inline void collect(RlwProcess* conformance, ServeProcess& server, ServedCertificate& into) {
  if (conformance != nullptr) {
    into.conformance.code = conformance->wait();
    into.conformance.out = conformance->out();
    into.conformance.err = conformance->err();
    if (into.conformance.code == 0) into.certificate = parseJson(into.conformance.out);
  }
  into.server_exit = server.terminate();
  into.server_err = server.err();
  into.server_out = server.out();
}

inline const CertificateRuns& certificateRuns() {
  static const CertificateRuns runs = [] {
    CertificateRuns r;
    ServeProcess server({"--cell", "emulator", "--time", "lockstep", "--robot-port", "0", "--sensor-port", "0"});
    r.served.serving = server.waitUntilServing();
    std::unique_ptr<RlwProcess> remote;
    if (r.served.serving) remote = servedConformance(Deployment::kWhole, server.robot_port, server.sensor_port);

    // The cell in two processes: the sensor PC's half first, then the robot's half driving it.
    ServeProcess sensor_pc({"--cell", "emulator", "--sensor-only", "--time", "lockstep", "--sensor-port", "0",
                            "--world-port", "0", "--trigger-port", "0"});
    const int sensor_port = sensor_pc.servingPort("on sensor port ");
    const int world_port = sensor_pc.servingPort("world port ");
    const int trigger_port = sensor_pc.servingPort("trigger port ");
    std::unique_ptr<ServeProcess> robot;
    std::unique_ptr<RlwProcess> split;
    if (sensor_port > 0 && world_port > 0 && trigger_port > 0) {
      robot = std::make_unique<ServeProcess>(std::vector<std::string>{
          "--cell", "emulator", "--robot-only", "--time", "lockstep", "--robot-port", "0", "--world",
          "tcp://127.0.0.1:" + std::to_string(world_port), "--trigger-udp", "127.0.0.1:" + std::to_string(trigger_port)});
      const int robot_port = robot->servingPort("on robot port ");
      r.split.serving = robot_port > 0;
      if (r.split.serving) split = servedConformance(Deployment::kTwoProcesses, robot_port, sensor_port);
    }

    r.local = makeEmulatorCertificate();
    collect(remote.get(), server, r.served);
    if (robot) collect(split.get(), *robot, r.split);
    r.sensor_pc_exit = sensor_pc.terminate();
    r.sensor_pc_err = sensor_pc.err();
    r.sensor_pc_out = sensor_pc.out();
    return r;
  }();
  return runs;
}

inline const EmulatorCertificate& emulatorCertificate() { return certificateRuns().local; }
inline const ServedCertificate& servedCertificate() { return certificateRuns().served; }
inline const ServedCertificate& splitCertificate() { return certificateRuns().split; }

/// The checks of a certificate of one profile.
inline std::vector<google::protobuf::Struct> checksOfProfile(const google::protobuf::Struct& certificate,
                                                              const std::string& profile) {
  std::vector<google::protobuf::Struct> out;
  for (const auto& c : certificate.fields().at("checks").list_value().values()) {
    if (c.struct_value().fields().at("profile").string_value() == profile) out.push_back(c.struct_value());
  }
  return out;
}

}  // namespace rlw::cli::test
