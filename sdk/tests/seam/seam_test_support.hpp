// seam_test_support.hpp — the standard seams' parameters placed in their own product frame H
// (T_B_H the identity), for the seam tests.
#pragma once

#include "rlw/seam/standard_seam.hpp"

namespace rlw::test {

inline StandardSeamParameters inProductFrame() {
  StandardSeamParameters p;
  p.T_B_H = Pose::identity();
  return p;
}

}  // namespace rlw::test
