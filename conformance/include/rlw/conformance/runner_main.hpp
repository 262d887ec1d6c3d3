// rlw/conformance/runner_main.hpp — runnerMain: the main() of a vendor's own conformance runner, the
// program that rlw_add_conformance() builds around an adapter's factory (docs/vendor-guide.md).
// It runs the profiles against every adapter registered in the program, like `rlw conformance`:
//
//   runner [--profile NAME[,NAME...]] [--check NAME[,NAME...]] [--json FILE] [--junit FILE]
//          [--html FILE] | --list | --help
//
// the certificate (JSON) on standard output or written whole to --json FILE, the summary on
// standard error, JUnit XML to --junit FILE, the HTML report (html_report.hpp, the page of
// `rlw conformance --html`) to --html FILE; --check runs only the checks named, a partial
// certificate that says so; exit 0 when every check passed (or was skipped: not verified),
// 1 when one failed or a file could not be written, 2 for a wrong command line.
#pragma once

namespace rlw::conformance {

int runnerMain(int argc, const char* const* argv);

}  // namespace rlw::conformance
