// rlw/sensor/sensor_noise.hpp — noise and quantisation of the sensor features (thesis 3.5.2,
// eq. 3.27, table 3.1).
#pragma once

#include "rlw/core/random.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw {

/// s_nq = q · round((s_nom + U[−m, m)) / q) for each of s_x, s_y, s_z, s_rx, with m = spec.noise
/// and q = spec.quantisation of that feature: noise first, quantisation second (docs/errata.md). A zero
/// q leaves the noisy value unrounded. An onsheet measurement draws exactly four numbers from
/// `rng`, in the order s_x, s_y, s_z, s_rx, whatever the amounts; an off-sheet one is returned
/// unchanged and draws none.
SensorFeatures applyNoiseAndQuantisation(const SensorFeatures& nominal, const LaserLineSensorSpec& spec,
                                         Random& rng) noexcept;

}  // namespace rlw
