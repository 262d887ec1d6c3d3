// conformance_command.cpp — `rlw conformance`: certifies robot adapters, and the cells they make
// with sensor adapters, against the conformance profiles (docs/conformance.md;
// docs/conformance.md). The JSON certificate goes to standard output (or --json FILE), the
// readable summary to standard error, JUnit XML to --junit FILE; the exit code is 1 when a check
// fails.
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "json_writer.hpp"
#include "rlw/conformance/certificate_json.hpp"
#include "rlw/conformance/html_report.hpp"
#include "rlw/conformance/junit_xml.hpp"
#include "rlw/conformance/profile.hpp"
#include "rlw/conformance/remote_target.hpp"
#include "rlw/conformance/report_summary.hpp"
#include "rlw/conformance/runner.hpp"
#include "rlw/remote/address.hpp"
#include "rlw/remote/token.hpp"

namespace rlw::cli {
namespace conformance_command {

constexpr std::string_view kWords = "conformance";

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("none") : out;
}

Status checkRobot(std::string_view name) {
  if (remote::Address::looksLikeAddress(std::string(name))) return {};  // parsed in useServers
  const std::vector<std::string> known = conformance::registeredAdapters();
  if (std::find(known.begin(), known.end(), name) != known.end()) return {};
  return Error::format(ErrorKind::kNotFound, "unknown robot adapter '{}'; this build certifies: {}, or a server tcp://HOST:PORT", name,
                       joined(known));
}

Status checkSensor(std::string_view name) {
  if (remote::Address::looksLikeAddress(std::string(name))) return {};  // parsed in useServers
  const std::vector<std::string> known = conformance::registeredSensors();
  if (std::find(known.begin(), known.end(), name) != known.end()) return {};
  return Error::format(ErrorKind::kNotFound, "unknown sensor adapter '{}'; this build certifies: {}, or a server tcp://HOST:PORT", name,
                       joined(known));
}

constexpr OptionSpec kOptions[] = {
    OptionSpec::names("robot",
                      "the robot adapters to certify, comma-separated (--list names them), or a server: "
                      "tcp://HOST:PORT or tls://HOST:PORT",
                      8, checkRobot),
    OptionSpec::names("sensor",
                      "the sensor adapters on them, comma-separated, for the cell profiles (Cell.Sync), or the "
                      "sensor's server",
                      8, checkSensor),
    OptionSpec::inputFile("token-file", "the token the servers need (a file; for --robot tcp://...)"),
    OptionSpec::inputFile("tls-ca", "the certificate a tls://... server's must be or be signed by (PEM)"),
    OptionSpec::names("profile", "the profiles to run, comma-separated (default: all; --list names them)", 8,
                      checkWith<conformance::findProfile>),
    OptionSpec::names("check",
                      "run only these checks, comma-separated (--list names them): a partial certificate, "
                      "which says so",
                      128, conformance::findCheck),
    OptionSpec::outputFile("junit", "also write JUnit XML to this file"),
    OptionSpec::outputFile("html", "also write a self-contained HTML report to this file"),
    OptionSpec::outputFile("json", "write the JSON certificate to this file instead of standard output"),
    OptionSpec::flag("list", "print the adapters, profiles and checks as JSON and run nothing").withNothingElse(),
};

int list(Io& io) {
  JsonWriter w;
  w.beginObject().key("robots").beginArray();
  for (const std::string& a : conformance::registeredAdapters()) w.value(a);
  w.endArray().key("sensors").beginArray();
  for (const std::string& a : conformance::registeredSensors()) w.value(a);
  w.endArray().key("profiles").beginArray();
  for (const conformance::Profile& p : conformance::profiles()) {
    w.beginObject()
        .key("name")
        .value(p.name)
        .key("description")
        .value(p.description)
        .key("needs_sensor")
        .value(p.needs_sensor)
        .key("checks")
        .beginArray();
    for (const std::string& c : conformance::registeredChecks(p)) w.value(c);
    w.endArray().endObject();
  }
  w.endArray().endObject();
  printLine(io, w.str());
  return kExitOk;
}

// --robot tcp://HOST:PORT [--sensor tcp://HOST:PORT]: the adapter "remote" at those servers.
Status useServers(const Arguments& args, conformance::RunOptions& options) {
  const auto isAddress = [](const std::string& name) { return remote::Address::looksLikeAddress(name); };
  const bool robot_server = std::any_of(options.adapters.begin(), options.adapters.end(), isAddress);
  const bool sensor_server = std::any_of(options.sensors.begin(), options.sensors.end(), isAddress);
  const bool named_remote =
      std::find(options.adapters.begin(), options.adapters.end(), conformance::kRemoteAdapter) != options.adapters.end();
  if (!robot_server && (sensor_server || named_remote)) {
    return Error(ErrorKind::kInvalidArgument,
                 "a served cell is named by its servers' addresses: --robot tcp://HOST:PORT [--sensor tcp://HOST:PORT]");
  }
  if (!robot_server) return {};
  if (options.adapters.size() != 1 || options.sensors.size() > 1 || (!options.sensors.empty() && !sensor_server)) {
    return Error(ErrorKind::kInvalidArgument,
                 "give one robot server (--robot tcp://HOST:PORT) and at most one sensor server (--sensor tcp://HOST:PORT)");
  }
  conformance::RemoteTarget target;
  for (const std::string& address : {options.adapters.front(), options.sensors.empty() ? std::string() : options.sensors.front()}) {
    if (address.empty()) continue;
    if (const Result<remote::Address> parsed = remote::Address::parse(address); !parsed.ok()) return parsed.error();
  }
  target.robot_address = options.adapters.front();
  target.sensor_address = options.sensors.empty() ? std::string() : options.sensors.front();
  if (const auto file = args.value("token-file")) {
    const Result<std::string> token = remote::readTokenFile(*file);
    if (!token.ok()) return token.error();
    target.options.token = *token;
  }
  target.options.tls_ca_file = args.value("tls-ca").value_or("");
  conformance::setRemoteTarget(target);
  options.adapters = {std::string(conformance::kRemoteAdapter)};
  if (!options.sensors.empty()) options.sensors = {std::string(conformance::kRemoteAdapter)};
  return {};
}

int run(const Arguments& args, Io& io) {
  if (args.has("list")) return list(io);
  conformance::RunOptions options;
  options.adapters = args.names("robot");
  options.profiles = args.names("profile");
  options.sensors = args.names("sensor");
  options.checks = args.names("check");
  if (!options.sensors.empty() && !options.profiles.empty()) {
    // A sensor that no chosen profile uses would be dropped without a word: the options conflict.
    bool used = false;
    for (const std::string& name : options.profiles) {
      const Result<conformance::Profile> p = conformance::findProfile(name);
      used = used || (p.ok() && p->needs_sensor);
    }
    if (!used) {
      return reportUsageError(io, kWords,
                              Error::format(ErrorKind::kInvalidArgument,
                                            "--sensor {} is given but no profile of --profile {} uses a sensor; drop "
                                            "--sensor or add a cell profile (Cell.Sync)",
                                            joined(options.sensors), joined(options.profiles)));
    }
  }
  if (const Status servers = useServers(args, options); !servers.ok()) {
    return servers.error().kind() == ErrorKind::kIo ? reportError(io, kWords, servers.error())
                                                    : reportUsageError(io, kWords, servers.error());
  }
  // The servers are this run's only: a later run in this process (a test binary) starts without.
  struct ForgetServers {
    ~ForgetServers() { conformance::setRemoteTarget({}); }
  } forget;
  const Result<conformance::ConformanceReport> report = conformance::runConformance(options);
  if (!report.ok()) {
    // Names and combinations are checked before anything runs: those are the command line's.
    const ErrorKind kind = report.error().kind();
    return kind == ErrorKind::kNotFound || kind == ErrorKind::kInvalidArgument
               ? reportUsageError(io, kWords, report.error())
               : reportError(io, kWords, report.error());
  }
  io.err << conformance::reportSummary(*report);
  const std::string certificate = conformance::certificateJson(*report);
  if (args.has("junit")) {
    if (const Status written = writeOutputFile(args, "junit", conformance::junitXml(*report)); !written) {
      return reportError(io, kWords, written.error());
    }
  }
  if (args.has("html")) {
    if (const Status written = writeOutputFile(args, "html", conformance::htmlReport(*report)); !written) {
      return reportError(io, kWords, written.error());
    }
  }
  if (args.has("json")) {
    if (const Status written = writeOutputFile(args, "json", certificate + '\n'); !written) {
      return reportError(io, kWords, written.error());
    }
  } else if (!printLine(io, certificate)) {
    return kExitFailed;  // run() names standard output
  }
  return report->passed() ? kExitOk : kExitFailed;
}

}  // namespace conformance_command

const Command kConformanceCommand = {
    "conformance",
    "certify robot (and sensor) adapters: run the conformance profiles, write the certificate",
    "rlw conformance --robot NAME[,NAME...] [--sensor NAME[,NAME...]] [--profile NAME[,NAME...]]\n"
    "                [--check NAME[,NAME...]] [--junit FILE] [--html FILE] [--json FILE] | --list\n"
    "rlw conformance --robot tcp://HOST:PORT [--sensor tcp://HOST:PORT] [--token-file F] [--tls-ca F] ...",
    "Runs the conformance profiles against the adapters this build certifies, each check on a fresh\n"
    "robot (or cell), with googletest in a child of this process. The robot profiles (Robot.Motion)\n"
    "need --robot; the cell profiles (Cell.Sync) test a robot with a sensor on it and need --sensor\n"
    "too. Default: every robot profile, and every cell profile registered for the robot and sensor\n"
    "given. Prints the\n"
    "JSON certificate (suite, SDK and git versions, the robot and sensor adapters, every check with\n"
    "its verdict and its figures against their thresholds) on standard output, or writes it to\n"
    "--json FILE; prints a readable summary, one line per check and per figure, on standard error;\n"
    "writes JUnit XML to --junit FILE and a self-contained HTML report to --html FILE. --check runs\n"
    "only the checks named (of the chosen profiles; the default profiles narrowed to those that have\n"
    "one), e.g. to re-run one that failed: its certificate is partial and says so (selected_checks,\n"
    "the summary, the report). Exit code 0 when every check passed or was not verified, 1 when\n"
    "one failed or a file could not be written, 2 for an unknown robot, sensor, profile or check, a cell\n"
    "profile without --sensor, a --sensor no chosen profile uses, or a --profile none of whose checks\n"
    "is selected. Files are written whole or not at\n"
    "all (a temporary file beside them, renamed when complete). Both profiles take about a second\n"
    "(release build; some 10 s under the sanitizers).\n"
    "--list prints {\"robots\":[...],\"sensors\":[...],\"profiles\":[{\"name\",\"description\",\n"
    "\"needs_sensor\",\"checks\"}]}. Checks, figures and thresholds: docs/conformance.md.\n"
    "With server addresses the adapter is \"remote\": the checks run against a server of the RLW wire\n"
    "protocol in another process (rlw serve, a vendor's runtime), no adapter code compiled in; a\n"
    "test cell (rlw serve --cell emulator) makes a fresh cell for every check of every profile, a real\n"
    "one's checks that need that end not verified, saying why (docs/protocol.md).",
    conformance_command::kOptions,
    conformance_command::run};

}  // namespace rlw::cli
