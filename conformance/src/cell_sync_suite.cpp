// cell_sync_suite.cpp — the tests of the abstract suite CellSync, profile Cell.Sync
// (rlw/conformance/cell_sync_suite.hpp): one per check of cell_sync_checks.hpp, each making its own
// cells from the factory the suite is instantiated with.
#include "rlw/conformance/cell_sync_suite.hpp"

#include <fmt/format.h>

#include "cell_recording.hpp"
#include "rlw/conformance/cell_sync_checks.hpp"
#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"

namespace rlw::conformance {

CellFactory CellSync::factory() const {
  const NamedCellFactory& param = GetParam();
  return [&param](const CellConditions& conditions) -> Result<CellUnderTest> {
    Result<CellUnderTest> made = param.make(conditions);
    if (!made.ok()) return made;
    if (made->robot == nullptr || made->sensor == nullptr || made->clock == nullptr) {
      return Error(ErrorKind::kInternal, "the cell factory gave no robot, sensor or clock");
    }
    if (const Status recorded = recordCellAdapters(param.robot, param.sensor, *made->robot, *made->sensor); !recorded) {
      return recorded.error();
    }
    return made;
  };
}

std::string cellFactoryName(const testing::TestParamInfo<NamedCellFactory>& info) {
  return fmt::format("{}{}{}", info.param.robot, kCellNameSeparator, info.param.sensor);
}

TEST_P(CellSync, FindsTheDelay) { reportOutcome(checkFindsTheDelay(factory())); }

TEST_P(CellSync, SynchronisedResidual) { reportOutcome(checkSynchronisedResidual(factory())); }

TEST_P(CellSync, FindsAnotherDelay) { reportOutcome(checkFindsAnotherDelay(factory())); }

TEST_P(CellSync, LostResultsNotMispaired) { reportOutcome(checkLostResultsNotMispaired(factory())); }

TEST_P(CellSync, DelayRepeatable) { reportOutcome(checkDelayRepeatable(factory())); }

TEST_P(CellSync, ResultsAccountedFor) { reportOutcome(checkResultsAccountedFor(factory())); }

TEST_P(CellSync, FreeRunningIsWorse) { reportOutcome(checkFreeRunningIsWorse(factory())); }

}  // namespace rlw::conformance
