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
#include <string_view>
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
  /// Check names, as registeredChecks() gives them ("SynchronisedResidual"); empty: every check of
  /// the profiles. A selection runs those checks only, of the chosen profiles that hold one (the
  /// default profiles narrowed to them), and its report is partial: it names the checks selected
  /// (ConformanceReport::selected_checks), so that it is never mistaken for a whole certificate.
  std::vector<std::string> checks = {};
};

/// The robot adapters the suites of this binary are instantiated for, sorted.
std::vector<std::string> registeredAdapters();

/// The sensor adapters of the cells the cell suites of this binary are instantiated for, sorted.
std::vector<std::string> registeredSensors();

/// The checks of a profile (test names without the robot's name), in the order they run.
std::vector<std::string> registeredChecks(const Profile& profile);

/// Whether some profile of this binary has a check of that name; kNotFound lists the names allowed.
Status findCheck(std::string_view name);

/// Runs the checks and reports them. kNotFound for an unknown adapter or profile, a robot and
/// sensor adapter that make no registered cell, or a selected check that no profile of the run has
/// (the message lists the names allowed); kInvalidArgument without a robot adapter, for a cell
/// profile chosen without a sensor adapter, or for a profile chosen by name none of whose checks is
/// selected; kInternal when the run itself failed (the child process crashed: its stderr says
/// where).
Result<ConformanceReport> runConformance(const RunOptions& options);

}  // namespace rlw::conformance
