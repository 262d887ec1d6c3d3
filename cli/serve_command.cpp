// serve_command.cpp — `rlw serve`: the emulated cell in its own process, served over the RLW wire
// protocol (docs/protocol.md): the robot controller's port (thesis 2.4: RobotSocket, 4000) with
// the robot, its laser, its clock and the test-cell controls, and the sensor's port (SensorSocket,
// 2000). One line per connection, handshake and fault on standard error; on SIGINT or SIGTERM the
// robot is brought to rest, its power switched off, and a JSON summary printed on standard output.
#include <ostream>
#include <string>

#include "command.hpp"
#include "emulated_served_cell.hpp"
#include "json_writer.hpp"
#include "rlw/remote/server.hpp"
#include "rlw/remote/token.hpp"

namespace rlw::cli {
namespace serve_command {

constexpr std::string_view kWords = "serve";

constexpr OptionSpec kOptions[] = {
    {"cell", true, "the cell to serve: emulator (the only one; required)"},
    {"robot-port", true, "the robot controller's port (default 4000; 0: any free port, logged)"},
    {"sensor-port", true, "the sensor's port (default 2000; 0: any free port, logged)"},
    {"listen", true, "the address to listen on (default 127.0.0.1; any other needs --token-file)"},
    {"time", true, "lockstep (the cell advances when its owner sleeps) or realtime (default)"},
    {"token-file", true, "a file holding the token clients must send (at least 16 bytes)"},
    {"tls-cert", true, "TLS on both ports: the server's certificate chain (PEM); needs --tls-key"},
    {"tls-key", true, "the TLS private key (PEM)"},
    {"heartbeat-ms", true, "close a connection silent for longer, ms (default 5000)"},
    {"arm", true, "the emulated arm: rx90 (default) or rx130"},
    {"seed", true, "seed of the emulated cell (default 1)"},
    {"trigger-udp", true, "also send every trigger as a UDP datagram to HOST:PORT (thesis 6.5.1)"},
    {"record-dir", true, "write every connection's received bytes to DIR/connection-N.bin (fuzzing seeds)"},
};

Result<std::uint16_t> port(const Arguments& args, std::string_view name, std::uint16_t fallback) {
  const Result<std::uint64_t> value = args.unsignedInteger(name, fallback);
  if (!value.ok()) return value.error();
  if (*value > 65535) {
    return Error::format(ErrorKind::kInvalidArgument, "--{} {}: give a port from 0 to 65535", name, *value);
  }
  return static_cast<std::uint16_t>(*value);
}

int run(const Arguments& args, Io& io) {
  const std::string cell = args.value("cell").value_or("");
  if (cell != "emulator") {
    return reportError(io, kWords,
                       Error::format(ErrorKind::kInvalidArgument, "--cell '{}': the cell to serve is emulator", cell),
                       true);
  }
  const Result<std::uint16_t> robot_port = port(args, "robot-port", remote::kDefaultRobotPort);
  if (!robot_port.ok()) return reportError(io, kWords, robot_port.error(), true);
  const Result<std::uint16_t> sensor_port = port(args, "sensor-port", remote::kDefaultSensorPort);
  if (!sensor_port.ok()) return reportError(io, kWords, sensor_port.error(), true);
  if (*robot_port != 0 && *robot_port == *sensor_port) {
    return reportError(io, kWords,
                       Error::format(ErrorKind::kInvalidArgument, "--robot-port and --sensor-port are both {}: give two",
                                     *robot_port),
                       true);
  }
  remote::ServerOptions options;
  const std::string time = args.value("time").value_or("realtime");
  if (time == "lockstep") {
    options.time_mode = remote::TimeMode::kLockstep;
  } else if (time != "realtime") {
    return reportError(
        io, kWords, Error::format(ErrorKind::kInvalidArgument, "--time '{}': give lockstep or realtime", time), true);
  }
  if (const auto file = args.value("token-file")) {
    const Result<std::string> token = remote::readTokenFile(*file);
    if (!token.ok()) return reportError(io, kWords, token.error(), token.error().kind() == ErrorKind::kInvalidArgument);
    options.token = *token;
  }
  options.tls_certificate_file = args.value("tls-cert").value_or("");
  options.tls_private_key_file = args.value("tls-key").value_or("");
  const Result<std::uint64_t> heartbeat = args.unsignedInteger("heartbeat-ms", 5000);
  if (!heartbeat.ok()) return reportError(io, kWords, heartbeat.error(), true);
  if (*heartbeat < 10 || *heartbeat > 3'600'000) {
    return reportError(io, kWords,
                       Error::format(ErrorKind::kInvalidArgument, "--heartbeat-ms {}: give 10 to 3600000 ms", *heartbeat),
                       true);
  }
  options.heartbeat_timeout = std::chrono::milliseconds(*heartbeat);
  options.trigger_destination = args.value("trigger-udp").value_or("");
  options.record_directory = args.value("record-dir").value_or("");
  options.stop_on_signals = true;
  options.log = [&io](std::string_view line) { io.err << "rlw serve: " << line << std::endl; };

  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  const Result<RobotSpec> arm = RobotSpec::fromName(args.value("arm").value_or("rx90"));
  if (!arm.ok()) return reportError(io, kWords, arm.error(), true);
  config.robot = *arm;
  const Result<std::uint64_t> seed = args.unsignedInteger("seed", 1);
  if (!seed.ok()) return reportError(io, kWords, seed.error(), true);
  config.seed = *seed;
  config.time_scale = options.time_mode == remote::TimeMode::kLockstep ? 0.0 : 1.0;
  Result<std::unique_ptr<EmulatedServedCell>> served = EmulatedServedCell::create(config);
  if (!served.ok()) return reportError(io, kWords, served.error());

  Result<std::unique_ptr<remote::Server>> server = remote::Server::create(**served, options);
  if (!server.ok()) return reportError(io, kWords, server.error());
  const std::string host = args.value("listen").value_or("127.0.0.1");
  const Result<std::uint16_t> robot = (*server)->listen({host, *robot_port, remote::Services::robotPort()});
  if (!robot.ok()) return reportError(io, kWords, robot.error());
  const Result<std::uint16_t> sensor = (*server)->listen({host, *sensor_port, remote::Services::sensorPort()});
  if (!sensor.ok()) return reportError(io, kWords, sensor.error());
  io.err << "rlw serve: serving the emulated " << config.robot.name << " (" << time << ") on robot port " << *robot
         << " and sensor port " << *sensor << std::endl;
  (*server)->run();

  const remote::ServerStats stats = (*server)->stats();
  JsonWriter w;
  w.beginObject();
  w.key("cell").value("emulator");
  w.key("time").value(time);
  w.key("robot_port").value(static_cast<std::uint64_t>(*robot));
  w.key("sensor_port").value(static_cast<std::uint64_t>(*sensor));
  w.key("connections").value(stats.connections_accepted);
  w.key("requests").value(stats.requests);
  w.key("protocol_errors").value(stats.protocol_errors);
  w.key("stream_entries_dropped").value(stats.stream_entries_dropped);
  w.key("cpu_s").value(nsToSeconds(stats.cpu_time_ns));
  w.endObject();
  io.out << w.str() << '\n';
  return kExitOk;
}

}  // namespace serve_command

const Command kServeCommand = {
    "serve",
    "serve the emulated cell over the RLW wire protocol (robot port 4000, sensor port 2000)",
    "rlw serve --cell emulator [--robot-port 4000] [--sensor-port 2000] [--listen ADDR]\n"
    "          [--time lockstep|realtime] [--token-file F] [--tls-cert F --tls-key F] [--heartbeat-ms MS]\n"
    "          [--arm rx90|rx130] [--seed N] [--trigger-udp HOST:PORT] [--record-dir DIR]",
    "Runs the emulated cell in this process and serves it over the RLW wire protocol\n"
    "(docs/protocol.md): the robot controller's port with the robot, its laser, its clock and the\n"
    "test-cell controls (a fresh cell, the emergency stop, the truth), and the sensor's port.\n"
    "Clients connect as tcp://HOST:PORT (tls://… with --tls-cert); the first to ask owns the robot,\n"
    "the others observe. realtime: the cell follows the wall clock; lockstep: it advances only when\n"
    "its owner sleeps on its clock, as fast as the machine allows. Listening beyond loopback needs\n"
    "--token-file. One line per connection, handshake and fault on standard error; on SIGINT or\n"
    "SIGTERM the robot is brought to rest and its power switched off, then\n"
    "{\"cell\",\"time\",\"robot_port\",\"sensor_port\",\"connections\",\"requests\",\"protocol_errors\",\n"
    "\"stream_entries_dropped\",\"cpu_s\"} is printed on standard output. Exit code 2 for a wrong\n"
    "command line, 1 when a port cannot be opened.",
    serve_command::kOptions,
    serve_command::run};

}  // namespace rlw::cli
