// rlw/emulator/i_world_link.hpp — IWorldLink: the robot's half of an emulated cell split over two
// processes tells the sensor PC's half how the world moved (rlw/remote/world_step.hpp; docs/emulator.md,
// "A cell in two processes"). A real cell needs no such link: its sensor sees the real arm.
//
// follow() returns once the sensor PC's half has stepped the cycles — read each cycle's trigger
// datagrams from its socket and taken its images — so that the two halves keep one time, in
// lockstep as in real time. It may allocate (it is the emulation's link, not the controller's
// cycle); the cycles are not kept.
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/remote/world_step.hpp"

namespace rlw {

class IWorldLink {
 public:
  virtual ~IWorldLink() = default;
  virtual Status follow(const remote::WorldStep& step) = 0;
};

}  // namespace rlw
