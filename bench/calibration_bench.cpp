// calibration_bench.cpp — BM_Calibration/<procedure>: one whole tool calibration of thesis ch. 4
// (the laser tool 4.2, the sensor tool 4.3, the combined procedure 4.4 with its laser tool
// calibration first) by the reference procedure on a fresh emulated calibration cell, the cell's
// making included. The cell runs in lockstep with its simulated clock (time_scale 0), so this is
// the wall time of the computation alone; the simulated time is reported as a counter.
#include <string>

#include <benchmark/benchmark.h>

#include "rlw/emulator/calibration_experiment.hpp"

namespace rlw {
namespace {

void BM_Calibration(benchmark::State& state) {
  const auto procedure = static_cast<CalibrationProcedure>(state.range(0));
  state.SetLabel(std::string(toString(procedure)));
  double simulated_s = 0.0;
  for (auto _ : state) {
    const Result<CalibrationRun> run = runReferenceCalibration(procedure, EmulatedCalibrationCellConfig{});
    if (!run.ok() || !run->result.converged) {
      state.SkipWithError("the calibration failed");
      return;
    }
    simulated_s = run->simulated_s;
    benchmark::DoNotOptimize(run->result.estimate);
  }
  state.counters["simulated_s"] = simulated_s;
}
BENCHMARK(BM_Calibration)
    ->Arg(static_cast<int>(CalibrationProcedure::kLaserTool))
    ->Arg(static_cast<int>(CalibrationProcedure::kSensorTool))
    ->Arg(static_cast<int>(CalibrationProcedure::kCombined))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rlw
