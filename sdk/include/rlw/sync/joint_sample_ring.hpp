// rlw/sync/joint_sample_ring.hpp — JointSampleRing: the bounded cyclic buffer of measured joint
// samples (t_k^R, q_k^m) that robot–sensor synchronisation interpolates in (thesis 6.5.1).
//
// Fixed capacity, allocated once; push() overwrites the oldest sample when full. Lookups take
// O(log capacity) and never allocate.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "rlw/core/units.hpp"
#include "rlw/interfaces/joint_sample.hpp"
#include "rlw/kinematics/joint_vector.hpp"

namespace rlw {

/// Where a time falls in the ring.
enum class BracketOutcome {
  kFound,      ///< samples k and k+1 with t_k ≤ t ≤ t_k+1
  kTooEarly,   ///< before the oldest sample kept (it was overwritten, or never recorded)
  kTooLate,    ///< after the newest sample: the robot has not yet reported that time
  kEmpty,
};

class JointSampleRing {
 public:
  /// Capacity in samples (250 = 1 s of a 4 ms controller). Must be at least 2.
  explicit JointSampleRing(std::size_t capacity);

  /// Appends a sample; samples must come in increasing time (older ones are ignored and counted).
  void push(const JointSample& sample) noexcept;

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return samples_.size(); }
  /// Samples pushed out of order (ignored).
  std::size_t rejected() const noexcept { return rejected_; }
  std::optional<Nanoseconds> oldestTime() const noexcept;
  std::optional<Nanoseconds> newestTime() const noexcept;

  /// The measured joints at time t by linear interpolation between the bracketing samples —
  /// eq. 6.27 with the corrected corrected weights:
  ///   q(t) = ((t_k+1 − t) q_k + (t − t_k) q_k+1) / (t_k+1 − t_k).
  BracketOutcome interpolate(Nanoseconds t, JointVector& q_measured) const noexcept;

 private:
  const JointSample& at(std::size_t i) const noexcept { return samples_[(head_ + i) % samples_.size()]; }

  std::vector<JointSample> samples_;
  std::size_t head_ = 0;  // index of the oldest
  std::size_t size_ = 0;
  std::size_t rejected_ = 0;
};

}  // namespace rlw
