// rlw/conformance/cell_tracking_suite.hpp — the abstract googletest suite of the profile
// Cell.Tracking (thesis 6.6): the fixture CellTracking, parameterised by a NamedTrackingCellFactory
// — a cell and the seam tracker to certify on it. A tracker (or a cell) is certified by
// instantiating it:
//
//   INSTANTIATE_TEST_SUITE_P(acme, rlw::conformance::CellTracking,
//                            testing::Values(rlw::conformance::NamedTrackingCellFactory{
//                                "rx90", "falldorf", "acme", &makeAcmeCell, &makeAcmeTracker}),
//                            rlw::conformance::trackingFactoryName);
//
// Tests are named "<robot adapter>/CellTracking.<Check>/<robot>_<tracker>_with_<sensor>".
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "rlw/conformance/tracking_cell_under_test.hpp"

namespace rlw::conformance {

class CellTracking : public testing::TestWithParam<NamedTrackingCellFactory> {
 protected:
  /// The cell factory of the parameter, recording the robot and sensor adapters of the first cell.
  TrackingCellFactory cells() const;
  /// The tracker factory of the parameter.
  TrackerFactory trackers() const;
};

/// "<robot>_<tracker>_with_<sensor>".
std::string trackingFactoryName(const testing::TestParamInfo<NamedTrackingCellFactory>& info);

}  // namespace rlw::conformance
