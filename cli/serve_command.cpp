// serve_command.cpp — `rlw serve`: the emulated cell in its own process, served over the RLW wire
// protocol (docs/protocol.md): the robot controller's port (thesis 2.4: RobotSocket, 4000) with
// the robot, its laser, its clock and the test-cell controls, and the sensor's port (SensorSocket,
// 2000) — or one half of the cell in two processes: `--robot-only` the controller's (its triggers
// as UDP datagrams to the sensor PC, its world to the sensor PC's world port), `--sensor-only` the
// sensor PC's (the sensor port, the trigger socket, the world port). One line per connection,
// handshake and fault on standard error; on SIGINT or SIGTERM the robot is brought to rest, its
// power switched off, and a JSON summary printed on standard output.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <thread>

#include "command.hpp"
#include "emulated_served_cell.hpp"
#include "json_writer.hpp"
#include "trigger_link_output.hpp"
#include "rlw/remote/connection.hpp"
#include "rlw/remote/remote_cell_control.hpp"
#include "rlw/remote/server.hpp"
#include "rlw/remote/token.hpp"
#include "rlw/remote/udp_trigger_input.hpp"
#include "rlw/remote/udp_trigger_output.hpp"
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
    OptionSpec::flag("robot-only",
                     "serve the robot controller's half of the cell (needs --world and a trigger destination)"),
    OptionSpec::flag("sensor-only", "serve the sensor PC's half of the cell (the sensor, trigger and world ports)"),
    OptionSpec::text("world", "--robot-only: the sensor PC's half's world port, tcp://HOST:PORT"),
    OptionSpec::integer("world-port", "--sensor-only: the world port its robot's half drives it on (0: any)", 65535)
        .byDefault("2002"),
    OptionSpec::integer("trigger-port", "--sensor-only: the UDP port the trigger datagrams arrive on (0: any)", 65535)
        .byDefault("2001"),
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
    // A cell in two processes.
    {OptionRule::Kind::kAtMostOne, "robot-only", "sensor-only"},
    {OptionRule::Kind::kNeeds, "robot-only", "world"},
    {OptionRule::Kind::kNeeds, "world", "robot-only"},
    {OptionRule::Kind::kAtMostOne, "robot-only", "sensor-port"},
    {OptionRule::Kind::kNeeds, "world-port", "sensor-only"},
    {OptionRule::Kind::kNeeds, "trigger-port", "sensor-only"},
    {OptionRule::Kind::kAtMostOne, "sensor-only", "robot-port"},
    {OptionRule::Kind::kAtMostOne, "sensor-only", "trigger-udp"},
    {OptionRule::Kind::kAtMostOne, "sensor-only", "record-dir"},
    // The world link is plain TCP (the emulation's, with the token): a split cell offers no TLS.
    {OptionRule::Kind::kAtMostOne, "sensor-only", "tls-cert"},
    {OptionRule::Kind::kAtMostOne, "robot-only", "tls-cert"},
};

// The robot's half keeps its world connection alive while its host is idle: a heartbeat three
// times per heartbeat timeout of the sensor PC's half (at most every second).
class WorldKeepAlive {
 public:
  explicit WorldKeepAlive(std::shared_ptr<remote::Connection> connection)
      : connection_(std::move(connection)),
        every_(connection_->session().heartbeat_timeout.count() > 0
                   ? std::clamp(connection_->session().heartbeat_timeout / 3, std::chrono::milliseconds(1),
                                std::chrono::milliseconds(1000))
                   : std::chrono::milliseconds(1000)),
        thread_([this] { run(); }) {}
  ~WorldKeepAlive() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  WorldKeepAlive(const WorldKeepAlive&) = delete;
  WorldKeepAlive& operator=(const WorldKeepAlive&) = delete;

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, every_, [this] { return stop_; })) {
      lock.unlock();
      (void)connection_->heartbeat();
      lock.lock();
    }
  }
  std::shared_ptr<remote::Connection> connection_;
  std::chrono::milliseconds every_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

void writeServerStats(JsonWriter& w, const remote::ServerStats& stats) {
  w.key("connections").value(stats.connections_accepted);
  w.key("requests").value(stats.requests);
  w.key("protocol_errors").value(stats.protocol_errors);
  w.key("stream_entries_dropped").value(stats.stream_entries_dropped);
  w.key("cpu_s").value(nsToSeconds(stats.cpu_time_ns));
}

// `--sensor-only`: the sensor PC's half. Its cell keeps the robot's half's time (time_scale 0 in
// either mode); the trigger datagrams arrive on the trigger port; the robot's half owns the world
// port.
int runSensorPc(const Arguments& args, Io& io, EmulatedCellConfig config, const remote::ServerOptions& options,
                const std::string& host, const std::string& time) {
  const auto sensor_port = static_cast<std::uint16_t>(args.integer("sensor-port"));
  const auto world_port = static_cast<std::uint16_t>(args.integer("world-port"));
  if (world_port != 0 && world_port == sensor_port) {
    return reportUsageError(io, kWords,
                            Error::format(ErrorKind::kInvalidArgument,
                                          "--sensor-port and --world-port are both {}: give two", world_port));
  }
  Result<std::unique_ptr<remote::UdpTriggerInput>> triggers =
      remote::UdpTriggerInput::open(host, static_cast<std::uint16_t>(args.integer("trigger-port")));
  if (!triggers.ok()) return failure(io, triggers.error());
  config.time_scale = 0.0;
  EmulatedServedCell::Links links;
  links.trigger_input = triggers->get();
  Result<std::unique_ptr<EmulatedServedCell>> served =
      EmulatedServedCell::create(config, EmulatedServedCell::Half::kSensorPc, links);
  if (!served.ok()) return failure(io, served.error());
  Result<std::unique_ptr<remote::Server>> server = remote::Server::create(**served, options);
  if (!server.ok()) return failure(io, server.error());
  const Result<std::uint16_t> sensor = (*server)->listen({host, sensor_port, remote::Services::sensorPort()});
  if (!sensor.ok()) return failure(io, sensor.error());
  const Result<std::uint16_t> world = (*server)->listen({host, world_port, remote::Services::worldPort()});
  if (!world.ok()) return failure(io, world.error());
  io.err << "rlw serve: serving the emulated " << config.robot.name << "'s sensor PC (" << time << ") on sensor port "
         << *sensor << ", world port " << *world << " and trigger port " << (*triggers)->port() << std::endl;
  (*server)->run();

  const TriggerRouteCounters route = (*served)->triggerRoute();
  JsonWriter w;
  w.beginObject();
  w.key("cell").value("emulator");
  w.key("half").value("sensor-pc");
  w.key("time").value(time);
  w.key("sensor_port").value(static_cast<std::uint64_t>(*sensor));
  w.key("world_port").value(static_cast<std::uint64_t>(*world));
  w.key("trigger_port").value(static_cast<std::uint64_t>((*triggers)->port()));
  w.key("triggers_received").value((*triggers)->received());
  w.key("triggers_missing").value(route.missing);
  w.key("datagrams_foreign").value(route.foreign);
  // The delay the last images really had (the sensor's truth) and the triggers' way, timed in real time.
  writeRealisedDelay(w, (*served)->cell().acquisitions());
  writeTriggerLink(w, route, time == "realtime");
  writeServerStats(w, (*server)->stats());
  w.endObject();
  return printLine(io, w.str()) ? kExitOk : kExitFailed;
}

// `--robot-only`: the robot controller's half. Its triggers leave as datagrams (the cell's trigger
// line sends them in the cycle), its world goes to the sensor PC's half's world port, which this
// process owns and keeps alive.
int runRobotHalf(const Arguments& args, Io& io, const EmulatedCellConfig& config, remote::ServerOptions options,
                 const std::string& host, const std::string& time, std::uint16_t robot_port) {
  const std::string destination = options.trigger_destination;
  if (destination.empty()) {
    return reportUsageError(io, kWords,
                            Error(ErrorKind::kInvalidArgument,
                                  "--robot-only needs the sensor PC's trigger port: give --trigger-udp HOST:PORT (or a "
                                  "controller configuration's trigger destination)"));
  }
  options.trigger_destination.clear();  // the cell sends them itself, in the cycle
  Result<std::unique_ptr<remote::UdpTriggerOutput>> triggers = remote::UdpTriggerOutput::open(destination);
  if (!triggers.ok()) return failure(io, triggers.error());
  remote::ConnectOptions connect;
  connect.client_name = "rlw serve --robot-only";
  connect.token = options.token;
  const std::string world_address = *args.value("world");
  Result<std::shared_ptr<remote::Connection>> world = remote::Connection::open(world_address, connect);
  if (!world.ok()) return failure(io, world.error());
  remote::RemoteCellControl sensor_pc(*world);
  EmulatedServedCell::Links links;
  links.trigger_output = triggers->get();
  links.sensor_pc = &sensor_pc;
  links.log = options.log;
  Result<std::unique_ptr<EmulatedServedCell>> served =
      EmulatedServedCell::create(config, EmulatedServedCell::Half::kRobot, links);
  if (!served.ok()) {
    const int code = failure(io, served.error());
    if (served.error().kind() == ErrorKind::kInvalidArgument) {
      io.err << "rlw serve: start both halves with the same --arm, --seed and --controller-config" << std::endl;
    }
    return code;
  }
  Result<std::unique_ptr<remote::Server>> server = remote::Server::create(**served, options);
  if (!server.ok()) return failure(io, server.error());
  const Result<std::uint16_t> robot = (*server)->listen({host, robot_port, remote::Services::robotPort()});
  if (!robot.ok()) return failure(io, robot.error());
  io.err << "rlw serve: serving the emulated " << config.robot.name << "'s robot controller (" << time
         << ") on robot port " << *robot << ", its sensor PC at " << world_address << ", triggers to " << destination
         << std::endl;
  {
    const WorldKeepAlive keep_alive(*world);
    (*server)->run();
  }

  const EmulatedServedCell& cell = **served;
  JsonWriter w;
  w.beginObject();
  w.key("cell").value("emulator");
  w.key("half").value("robot");
  w.key("time").value(time);
  w.key("robot_port").value(static_cast<std::uint64_t>(*robot));
  w.key("world").value(world_address);
  w.key("triggers_sent").value((*triggers)->sent());
  w.key("world_steps_failed").value(cell.worldStepsFailed());
  if (cell.worldStepsFailed() > 0) w.key("world_error").value(cell.lastWorldError());
  writeServerStats(w, (*server)->stats());
  w.endObject();
  return printLine(io, w.str()) ? kExitOk : kExitFailed;
}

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
  const std::string host = controller ? controller->listen_address : *args.value("listen");
  if (args.has("sensor-only")) return runSensorPc(args, io, config, options, host, time);
  if (args.has("robot-only")) return runRobotHalf(args, io, config, options, host, time, robot_port);
  Result<std::unique_ptr<EmulatedServedCell>> served = EmulatedServedCell::create(config);
  if (!served.ok()) return failure(io, served.error());

  Result<std::unique_ptr<remote::Server>> server = remote::Server::create(**served, options);
  if (!server.ok()) return failure(io, server.error());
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
  writeServerStats(w, stats);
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
    "          [--controller-config FILE]\n"
    "       rlw serve --cell emulator --sensor-only [--sensor-port 2000] [--trigger-port 2001] [--world-port 2002] ...\n"
    "       rlw serve --cell emulator --robot-only --world tcp://HOST:PORT --trigger-udp HOST:PORT [--robot-port 4000] ...",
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
    "The cell in two processes (docs/emulator.md): --sensor-only serves the sensor PC's half — the\n"
    "sensor port, the UDP trigger port and the world port its robot's half drives it on; --robot-only\n"
    "the robot controller's half, sending every trigger as a datagram to --trigger-udp and its world to\n"
    "the sensor PC's half at --world; start the sensor PC's half first, both with the same --arm,\n"
    "--seed and --controller-config, and give hosts both halves' ports.\n"
    "One line per connection, handshake and fault on standard error; on SIGINT or\n"
    "SIGTERM the robot is brought to rest and its power switched off, then\n"
    "{\"cell\",\"time\",\"robot_port\",\"sensor_port\",\"connections\",\"requests\",\"protocol_errors\",\n"
    "\"stream_entries_dropped\",\"cpu_s\"} is printed on standard output (a half says \"half\", its own ports\n"
    "and its side of the link: triggers and failed world steps; the sensor PC's half also the delay\n"
    "its images really had and, in real time, the triggers' way). Exit code 2 for a wrong\n"
    "command line, 1 when a port cannot be opened.",
    serve_command::kOptions,
    serve_command::run,
    serve_command::kRules};

}  // namespace rlw::cli
