// runner_main.cpp — the main() of a vendor's conformance runner (rlw/conformance/runner_main.hpp).
#include "rlw/conformance/runner_main.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "rlw/conformance/certificate_json.hpp"
#include "rlw/conformance/html_report.hpp"
#include "rlw/conformance/junit_xml.hpp"
#include "rlw/conformance/profile.hpp"
#include "rlw/conformance/report_summary.hpp"
#include "rlw/conformance/runner.hpp"
#include "rlw/core/printable_text.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw::conformance {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

constexpr std::string_view kUsage =
    "usage: {0} [--profile NAME[,NAME...]] [--check NAME[,NAME...]] [--json FILE] [--junit FILE]\n"
    "       [--html FILE] | --list | --help\n"
    "Runs the conformance profiles (default: every robot profile) against the adapters registered in\n"
    "this program; the certificate goes to standard output or --json FILE, the summary to standard\n"
    "error, JUnit XML to --junit FILE, a self-contained HTML report to --html FILE. --check runs only\n"
    "the checks named (to re-run one that failed): the certificate is partial and says so. Exit 0 when\n"
    "every check passed or was not verified, 1 when one failed or a file could not be written, 2 for a\n"
    "wrong command line.\n";

void printError(std::string_view program, std::string_view message) {
  const std::string line = printableText(std::string(program) + ": " + std::string(message));
  std::fprintf(stderr, "%s\n", line.c_str());
}

std::vector<std::string> split(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    out.emplace_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

bool writeStdout(std::string_view text) {
  return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
}

}  // namespace

int runnerMain(int argc, const char* const* argv) {
  const std::string program = argc > 0 && argv[0] != nullptr ? argv[0] : "conformance_runner";
  RunOptions options;
  options.adapters = registeredAdapters();
  std::string json_file;
  std::string junit_file;
  std::string html_file;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      std::string usage(kUsage);
      usage.replace(usage.find("{0}"), 3, program);
      return writeStdout(usage) ? kExitOk : kExitFailed;
    }
    if (arg == "--list") {
      list = true;
    } else if ((arg == "--profile" || arg == "--check" || arg == "--json" || arg == "--junit" || arg == "--html") &&
               has_value) {
      const std::string_view value = argv[++i];
      if (value.empty()) {
        printError(program, std::string(arg) + ": give a value");
        return kExitUsage;
      }
      if (arg == "--profile") {
        for (const std::string& name : split(value)) {
          if (const Result<Profile> p = findProfile(name); !p.ok()) {
            printError(program, std::string("--profile: ") + std::string(p.error().message()));
            return kExitUsage;
          }
          options.profiles.push_back(name);
        }
      } else if (arg == "--check") {
        for (const std::string& name : split(value)) {
          if (const Status known = findCheck(name); !known.ok()) {
            printError(program, std::string("--check: ") + std::string(known.error().message()));
            return kExitUsage;
          }
          options.checks.push_back(name);
        }
      } else {
        std::string& file = arg == "--json" ? json_file : arg == "--junit" ? junit_file : html_file;
        if (!file.empty()) {
          printError(program, std::string(arg) + " is given twice");
          return kExitUsage;
        }
        file = std::string(value);
      }
    } else {
      printError(program, "unknown option or missing value '" + std::string(arg) +
                              "'; allowed: --profile NAME[,NAME...], --check NAME[,NAME...], --json FILE, --junit "
                              "FILE, --html FILE, --list, --help");
      return kExitUsage;
    }
  }
  if (options.adapters.empty()) {
    printError(program, "no adapter is registered in this program (rlw_add_conformance names one)");
    return kExitUsage;
  }
  if (list) {
    std::string out = "{\"robots\":[";
    for (std::size_t i = 0; i < options.adapters.size(); ++i) {
      out += (i ? ",\"" : "\"") + printableText(options.adapters[i]) + "\"";
    }
    out += "]}\n";
    return writeStdout(out) ? kExitOk : kExitFailed;
  }
  const std::string files[] = {json_file, junit_file, html_file};
  for (std::size_t i = 0; i < std::size(files); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (!files[i].empty() && files[i] == files[j]) {
        printError(program, "--json, --junit and --html name the same file '" + files[i] + "'");
        return kExitUsage;
      }
    }
  }
  for (const std::string& file : files) {
    if (file.empty()) continue;
    if (const Status ok = checkWritable(file, "output file"); !ok) {
      printError(program, ok.error().message());
      return kExitFailed;
    }
  }
  const Result<ConformanceReport> report = runConformance(options);
  if (!report.ok()) {
    printError(program, report.error().message());
    const ErrorKind kind = report.error().kind();
    return kind == ErrorKind::kNotFound || kind == ErrorKind::kInvalidArgument ? kExitUsage : kExitFailed;
  }
  std::fputs(reportSummary(*report).c_str(), stderr);
  const std::string certificate = certificateJson(*report) + '\n';
  if (!junit_file.empty()) {
    if (const Status w = writeTextFile(junit_file, junitXml(*report), "--junit"); !w) {
      printError(program, w.error().message());
      return kExitFailed;
    }
  }
  if (!html_file.empty()) {
    if (const Status w = writeTextFile(html_file, htmlReport(*report), "--html"); !w) {
      printError(program, w.error().message());
      return kExitFailed;
    }
  }
  if (!json_file.empty()) {
    if (const Status w = writeTextFile(json_file, certificate, "--json"); !w) {
      printError(program, w.error().message());
      return kExitFailed;
    }
  } else if (!writeStdout(certificate)) {
    printError(program, "cannot write standard output");
    return kExitFailed;
  }
  return report->passed() ? kExitOk : kExitFailed;
}

}  // namespace rlw::conformance
