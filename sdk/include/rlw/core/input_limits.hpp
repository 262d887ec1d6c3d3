// rlw/core/input_limits.hpp — the bounds of what the SDK's edges accept: files, command lines and
// (later) the servers' wire. Everything read from outside is refused beyond these, with a message
// naming the bound, before any work is done: a value orders of magnitude beyond the workspace is a
// unit error or an attack, never a pose, and an input without a size bound can exhaust the memory
// of the machine that reads it. One definition, shared by every reader (docs/cli.md, "Ranges").
#pragma once

#include <cstddef>

namespace rlw {

/// The largest |coordinate| of a position, mm: 10 m, about seven times the reach of the largest
/// robot modelled (the RX130 reaches some 1.4 m from its shoulder). Further is not a place in a
/// welding cell.
inline constexpr double kMaxCoordinateMm = 10'000.0;

/// The largest |angle|, degrees, of a joint or of an X-Y-Z Euler angle: two turns. The RX90 and
/// RX130 joints turn at most ±270° (joint 6); two turns leave room for angles not yet wrapped.
inline constexpr double kMaxAngleDeg = 720.0;

/// The longest line of line-by-line input (a batch on standard input), bytes. A line holds one
/// pose or joint vector, some 100 bytes; 4 KiB leaves room for comments.
inline constexpr std::size_t kMaxInputLineBytes = 4096;

/// The largest seam file, bytes: 16 MiB, over five times the finest standard seam `rlw seam points`
/// prints (the curved seams every 0.01 mm, 2.8 MiB).
inline constexpr std::size_t kMaxSeamFileBytes = std::size_t{16} << 20U;

}  // namespace rlw
