// rlw/conformance/cell_calibration_suite.hpp — the abstract googletest suite of the profile
// Cell.Calibration (thesis ch. 4): the fixture CellCalibration, parameterised by a
// NamedCalibrationCell — the cell and the calibration implementation under test (googletest's
// "abstract tests" pattern). Its tests, one per check of cell_calibration_checks.hpp and procedure,
// are compiled into rlw::conformance; a cell, or a calibration, is certified by instantiating them
// under the robot adapter's name:
//
//   INSTANTIATE_TEST_SUITE_P(acme, rlw::conformance::CellCalibration,
//                            testing::Values(rlw::conformance::NamedCalibrationCell{
//                                "rx90", "acme", "falldorf", &makeAcmeCell, &makeAcmeCalibration}),
//                            rlw::conformance::calibrationCellName);
//
// Tests are named "<robot adapter>/CellCalibration.<Check>/<robot>_<implementation>_with_<sensor>".
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "rlw/conformance/calibration_cell_under_test.hpp"

namespace rlw::conformance {

class CellCalibration : public testing::TestWithParam<NamedCalibrationCell> {};

/// "<robot>_<implementation>_with_<sensor>".
std::string calibrationCellName(const testing::TestParamInfo<NamedCalibrationCell>& info);

}  // namespace rlw::conformance
