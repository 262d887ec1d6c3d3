// rlw/conformance/cell_sync_suite.hpp — the abstract googletest suite of the profile Cell.Sync
// (thesis 6.5): the fixture CellSync, parameterised by a NamedCellFactory (googletest's "abstract
// tests" pattern). Its tests, one per check of cell_sync_checks.hpp, are compiled into
// rlw::conformance; a cell is certified by instantiating them under the robot adapter's name:
//
//   using rlw::conformance::CellSync;
//   INSTANTIATE_TEST_SUITE_P(acme, CellSync,
//                            testing::Values(rlw::conformance::NamedCellFactory{"rx90", "falldorf",
//                            &makeAcmeCell}), rlw::conformance::cellFactoryName);
//
// Tests are named "<robot adapter>/CellSync.<Check>/<robot>_with_<sensor adapter>". Each records
// its figures, and the robot and sensor adapters its cell reports, for the certificate.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "rlw/conformance/cell_under_test.hpp"

namespace rlw::conformance {

class CellSync : public testing::TestWithParam<NamedCellFactory> {
 protected:
  /// The factory of the parameter, recording the robot and sensor adapters of the first cell it
  /// makes for this test.
  CellFactory factory() const;
};

/// "<robot>_with_<sensor>".
std::string cellFactoryName(const testing::TestParamInfo<NamedCellFactory>& info);

}  // namespace rlw::conformance
