// rlw/sync/trigger_log.hpp — TriggerLog: the times t_i^T at which the robot controller sent its
// trigger packets, kept by trigger index so that a sensor result is tied to its trigger by the
// index it carries, never by its arrival time (thesis 6.5.1; docs/errata.md, section 6.5).
//
// A fixed ring indexed by trigger index modulo the capacity; each slot remembers which index it
// holds, so an index that was overwritten (too old) or never sent is recognised, not mistaken
// for another; the triggers no result was taken for are counted (a lost result is simply missing:
// this is how many). Never allocates after construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rlw/core/units.hpp"
#include "rlw/interfaces/trigger_event.hpp"

namespace rlw {

enum class TriggerLookup {
  kFound,
  kUnknown,  ///< never recorded (an index the robot has not sent, or not yet logged)
  kStale,    ///< recorded once, but overwritten since by a later trigger: too old to place
  kTaken,    ///< already taken: a second result for the same trigger
};

class TriggerLog {
 public:
  /// Capacity in triggers (200 = 1 s at the Falldorf's 200 Hz). Must be at least 1.
  explicit TriggerLog(std::size_t capacity);

  void record(const TriggerEvent& event) noexcept;
  /// The send time of trigger `index`, without taking it.
  TriggerLookup find(std::uint64_t index, Nanoseconds& t_trigger) const noexcept;
  /// As find(), and marks the trigger taken, so that a duplicate result is recognised.
  TriggerLookup take(std::uint64_t index, Nanoseconds& t_trigger) noexcept;
  /// Marks trigger `index` answered without taking it (a result that says its trigger was
  /// skipped); no effect for an index not kept.
  void answer(std::uint64_t index) noexcept;
  /// Triggers no result was taken or answered for: those overwritten so, plus (a scan of the ring)
  /// those kept so now — results lost, or still on their way.
  std::size_t unanswered() const noexcept;

 private:
  struct Slot {
    std::uint64_t index = 0;
    Nanoseconds t_ns = 0;
    bool used = false;
    bool taken = false;
    bool answered = false;
  };
  std::vector<Slot> slots_;
  std::size_t overwritten_unanswered_ = 0;
};

}  // namespace rlw
