// rlw/conformance/emulated_cell_under_test.hpp — the emulated test cell (rlw/emulator/
// emulated_test_cell.hpp) as the Cell.Sync checks see it: through the interfaces, with its truth.
// Defined once, in the registration file of the adapter "emulator" (registered_adapters.cpp), and
// used there and by `rlw sim sync` (docs/conformance.md, "Certifying an adapter").
#pragma once

#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_test_cell.hpp"

namespace rlw::conformance {

/// The cell's robot, sensor and clock; its sensor tool at rest over the middle of its first seam;
/// its truth: the mean delay, the image behind every result index, the results lost. The cell is
/// the result's owner. kInternal when the scene has no seam to start on.
Result<CellUnderTest> emulatedCellUnderTest(const EmulatedTestCell& cell);

}  // namespace rlw::conformance
