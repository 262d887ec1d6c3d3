// serve_command.cpp — `rlw serve`: the emulated cell in its own process, served over the RLW wire
// protocol (docs/protocol.md): the robot controller's port (thesis 2.4: RobotSocket, 4000) with
// the robot, its laser, its clock and the test-cell controls, and the sensor's port (SensorSocket,
// 2000). One line per connection, handshake and fault on standard error; on SIGINT or SIGTERM the
// robot is brought to rest, its power switched off, and a JSON summary printed on standard output.
#include <optional>
#include <ostream>
#include <string>

#include "command.hpp"
#include "emulated_served_cell.hpp"
#include "json_writer.hpp"
#include "rlw/remote/server.hpp"
#include "rlw/remote/token.hpp"
#include "rlw/staubli_cs8/cs8_controller_config.hpp"

namespace rlw::cli {
namespace serve_command {

constexpr std::string_view kWords = "serve";

Status checkCell(std::string_view name) {
  if (name == "emulator") return {};
  return Error::format(ErrorKind::kInvalidArgument, "unknown cell '{}': the cell to serve is emulator", name);
}

Status checkTime(std::string_view name) {
  if (name == "lockstep" || name == "realtime") return {};
  return Error::format(ErrorKind::kInvalidArgument, "unknown time mode '{}': give lockstep or realtime", name);
}

Status checkListen(std::string_view host) {
  if (host.empty() || host.size() > 253 || host.find_first_of(" \t/:@") != std::string_view::npos) {
    // An IPv6 literal is not accepted here: the servers' addresses are IPv4 or names.
    return Error::format(ErrorKind::kInvalidArgument,
                         "--listen '{}': give an IPv4 address or a host name (127.0.0.1, 0.0.0.0, cell-pc)", host);
  }
  return {};
}

constexpr OptionSpec kOptions[] = {
    OptionSpec::text("cell", "the cell to serve: emulator (the only one)", checkCell).mandatory(),
    OptionSpec::integer("robot-port", "the robot controller's port (0: any free port, logged)", 65535)
        .byDefault("4000"),
    OptionSpec::integer("sensor-port", "the sensor's port (0: any free port, logged)", 65535).byDefault("2000"),
    OptionSpec::text("listen", "the address to listen on (any other than loopback needs --token-file)", checkListen)
        .byDefault("127.0.0.1"),
    OptionSpec::text("time", "lockstep (the cell advances when its owner sleeps) or realtime", checkTime)
        .byDefault("realtime"),
    OptionSpec::inputFile("token-file", "a file holding the token clients must send (one line, at least 16 bytes)"),
    OptionSpec::inputFile("tls-cert", "TLS on both ports: the server's certificate chain (PEM); needs --tls-key"),
    OptionSpec::inputFile("tls-key", "the TLS private key (PEM)"),
    OptionSpec::number("heartbeat-ms", "close a connection silent for longer")
        .within(Range::closed(10, 600'000), "ms",
                "longer than a few cycles of 4 ms, and an owner silent for ten minutes is gone")
        .byDefault("5000"),
    OptionSpec::text("arm", "the emulated arm: rx90 or rx130", checkWith<&RobotSpec::fromName>).byDefault("rx90"),
    OptionSpec::seed("seed of the emulated cell"),
    OptionSpec::text("trigger-udp", "also send every trigger as a UDP datagram to HOST:PORT (thesis 6.5.1)"),
    OptionSpec::text("record-dir", "write every connection's received bytes to DIR/connection-N.bin (fuzzing seeds)"),
    OptionSpec::inputFile("controller-config",
                          "a CS8 controller configuration (docs/adapters.md): the arm and its ranges, the cycle, buffer "
                          "and encoder step of the emulated controller; its listening address, robot port, token file "
                          "and trigger destination"),
};

// What the server refuses in what it was given (listening beyond loopback without a token, a
// certificate that does not load) is the command line's; a port that cannot be opened is not.
int failure(Io& io, const Error& error) {
  return error.kind() == ErrorKind::kInvalidArgument ? reportUsageError(io, kWords, error)
                                                      : reportError(io, kWords, error);
}

constexpr OptionRule kRules[] = {
    {OptionRule::Kind::kNeeds, "tls-cert", "tls-key"},
    {OptionRule::Kind::kNeeds, "tls-key", "tls-cert"},
    // The controller configuration says these itself.
    {OptionRule::Kind::kAtMostOne, "controller-config", "arm"},
    {OptionRule::Kind::kAtMostOne, "controller-config", "listen"},
    {OptionRule::Kind::kAtMostOne, "controller-config", "token-file"},
    {OptionRule::Kind::kAtMostOne, "controller-config", "trigger-udp"},
};

int run(const Arguments& args, Io& io) {
  // A controller configuration gives the arm, the controller's settings and where it serves.
  std::optional<Cs8ControllerConfig> controller;
  if (const auto file = args.value("controller-config")) {
    Result<Cs8ControllerConfig> loaded = Cs8ControllerConfig::load(*file);
    if (!loaded.ok()) return failure(io, loaded.error());
    controller = std::move(*loaded);
  }
  // --robot-port, given, wins over the file's (a test's free port).
  const auto robot_port = controller && !args.has("robot-port") ? controller->robot_port
                                                                 : static_cast<std::uint16_t>(args.integer("robot-port"));
  const auto sensor_port = static_cast<std::uint16_t>(args.integer("sensor-port"));
  if (robot_port != 0 && robot_port == sensor_port) {
    return reportUsageError(
        io, kWords,
        Error::format(ErrorKind::kInvalidArgument, "--robot-port and --sensor-port are both {}: give two", robot_port));
  }
  remote::ServerOptions options;
  const std::string time = *args.value("time");
  if (time == "lockstep") options.time_mode = remote::TimeMode::kLockstep;
  const std::optional<std::string> token_file =
      controller ? (controller->token_file.empty() ? std::nullopt : std::optional(controller->token_file))
                 : args.value("token-file");
  if (token_file) {
    const Result<std::string> token = remote::readTokenFile(*token_file);
    if (!token.ok()) {
      return token.error().kind() == ErrorKind::kInvalidArgument ? reportUsageError(io, kWords, token.error())
                                                                  : reportError(io, kWords, token.error());
    }
    options.token = *token;
  }
  options.tls_certificate_file = args.value("tls-cert").value_or("");
  options.tls_private_key_file = args.value("tls-key").value_or("");
  options.heartbeat_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(args.number("heartbeat-ms")));
  options.trigger_destination =
      controller ? controller->trigger_destination : args.value("trigger-udp").value_or("");
  options.record_directory = args.value("record-dir").value_or("");
  options.stop_on_signals = true;
  options.log = [&io](std::string_view line) { io.err << "rlw serve: " << line << std::endl; };

  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  if (controller) {
    config.robot = controller->controller.robot;
    config.motion.cycle_ns = controller->controller.motion.cycle_ns;
    config.motion.trajectory_capacity = controller->controller.motion.trajectory_capacity;
    config.encoder_resolution_rad = controller->controller.encoder_resolution_rad;
  } else {
    const Result<RobotSpec> arm = RobotSpec::fromName(*args.value("arm"));
    if (!arm.ok()) return reportUsageError(io, kWords, arm.error());
    config.robot = *arm;
  }
  config.seed = args.integer("seed");
  config.time_scale = options.time_mode == remote::TimeMode::kLockstep ? 0.0 : 1.0;
  Result<std::unique_ptr<EmulatedServedCell>> served = EmulatedServedCell::create(config);
  if (!served.ok()) return failure(io, served.error());

  Result<std::unique_ptr<remote::Server>> server = remote::Server::create(**served, options);
  if (!server.ok()) return failure(io, server.error());
  const std::string host = controller ? controller->listen_address : *args.value("listen");
  const Result<std::uint16_t> robot = (*server)->listen({host, robot_port, remote::Services::robotPort()});
  if (!robot.ok()) return failure(io, robot.error());
  const Result<std::uint16_t> sensor = (*server)->listen({host, sensor_port, remote::Services::sensorPort()});
  if (!sensor.ok()) return failure(io, sensor.error());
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
  return printLine(io, w.str()) ? kExitOk : kExitFailed;
}

}  // namespace serve_command

const Command kServeCommand = {
    "serve",
    "serve the emulated cell over the RLW wire protocol (robot port 4000, sensor port 2000)",
    "rlw serve --cell emulator [--robot-port 4000] [--sensor-port 2000] [--listen ADDR]\n"
    "          [--time lockstep|realtime] [--token-file F] [--tls-cert F --tls-key F] [--heartbeat-ms MS]\n"
    "          [--arm rx90|rx130] [--seed N] [--trigger-udp HOST:PORT] [--record-dir DIR]\n"
    "          [--controller-config FILE]",
    "Runs the emulated cell in this process and serves it over the RLW wire protocol\n"
    "(docs/protocol.md): the robot controller's port with the robot, its laser, its clock and the\n"
    "test-cell controls (a fresh cell, the emergency stop, the truth), and the sensor's port.\n"
    "Clients connect as tcp://HOST:PORT (tls://… with --tls-cert); the first to ask owns the robot,\n"
    "the others observe. realtime: the cell follows the wall clock; lockstep: it advances only when\n"
    "its owner sleeps on its clock, as fast as the machine allows. Listening beyond loopback needs\n"
    "--token-file. --controller-config FILE: a CS8 controller's configuration (docs/adapters.md) sets\n"
    "the arm, its joint ranges, the cycle, the buffer and the encoder step of the emulated controller,\n"
    "and where it serves (listen address, robot port, token file, trigger destination) instead of\n"
    "--arm, --listen, --token-file and --trigger-udp (a --robot-port given wins over the file's).\n"
    "One line per connection, handshake and fault on standard error; on SIGINT or\n"
    "SIGTERM the robot is brought to rest and its power switched off, then\n"
    "{\"cell\",\"time\",\"robot_port\",\"sensor_port\",\"connections\",\"requests\",\"protocol_errors\",\n"
    "\"stream_entries_dropped\",\"cpu_s\"} is printed on standard output. Exit code 2 for a wrong\n"
    "command line, 1 when a port cannot be opened.",
    serve_command::kOptions,
    serve_command::run,
    serve_command::kRules};

}  // namespace rlw::cli
