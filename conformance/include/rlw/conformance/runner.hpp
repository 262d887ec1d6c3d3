// rlw/conformance/runner.hpp — the conformance runner: runs the abstract suites of chosen profiles
// against chosen adapters with googletest and collects every check's verdict and figures into a
// ConformanceReport (docs/conformance.md).
//
// The adapters are those the suites of this binary are instantiated for (the registration file of
// a build names them). The run happens in a child process forked from this one — the same program,
// with no exec — because googletest runs its tests only once per process and not from inside a
// running test: so the runner can be called any number of times, also from a googletest binary,
// and an adapter that crashes fails the run instead of ending the caller. POSIX only.
#pragma once

#include <string>
#include <vector>

#include "rlw/conformance/conformance_report.hpp"
#include "rlw/conformance/profile.hpp"
#include "rlw/core/result.hpp"

namespace rlw::conformance {

struct RunOptions {
  /// Robot adapter names; at least one.
  std::vector<std::string> adapters;
  /// Profile names; empty: every robot profile, and every cell profile when sensors are named.
  std::vector<std::string> profiles;
  /// Sensor adapter names, for the cell profiles (Cell.Sync): each cell profile runs for every
  /// robot adapter with every sensor adapter.
  std::vector<std::string> sensors = {};
};

/// The robot adapters the suites of this binary are instantiated for, sorted.
std::vector<std::string> registeredAdapters();

/// The sensor adapters of the cells the cell suites of this binary are instantiated for, sorted.
std::vector<std::string> registeredSensors();

/// The checks of a profile (test names without the robot's name), in the order they run.
std::vector<std::string> registeredChecks(const Profile& profile);

/// Runs the checks and reports them. kNotFound for an unknown adapter or profile, or a robot and
/// sensor adapter that make no registered cell (the message lists the names allowed);
/// kInvalidArgument without a robot adapter, or for a cell profile chosen without a sensor
/// adapter; kInternal when the run itself failed (the child process crashed: its stderr says
/// where).
Result<ConformanceReport> runConformance(const RunOptions& options);

}  // namespace rlw::conformance
