// rlw/teaching/polyfit.hpp — the polyfit teaching algorithm (thesis 5.3.2, eq. 5.7–5.15): the next
// sensor tool location from a polynomial through the last seam locations.
//
// Position. The least-squares polynomial p(j) of order n through the last m + 1 positions
// ^F P_G,j, parameterised by the chord length from the window's first — the thesis' teach step j
// (eq. 5.7–5.8) times Δs while the steps are equal, and right when one is shorter (the last step of
// teaching, cut to end on the length); geometry/polynomial_fit.hpp — is evaluated with its
// derivative at the current location p, and the prediction is
//   ^F P_S,p+1 = p(p) + Δs ṗ(p) / |ṗ(p)|                                              (eq. 5.10)
// Orientation (eq. 5.11–5.15): r_z is the normalised mean of the window's surface normals (the z
// axes of G_j), r_x = ṗ(p) / |ṗ(p)|, r_y = r_z × r_x / |r_z × r_x|, r_x^c = r_y × r_z, and the
// predicted R = [r_x^c r_y r_z]. The orientation taken is slerp(R_S,p, R, K_γ): K_γ = 0 keeps the
// sensor's current orientation, 1 takes the prediction. The thesis' indices in eq. 5.11–5.15 are
// garbled (p, n and m mixed); the window here is the same m + 1 locations for every part.
// Fewer locations than the polynomial needs: the order drops to what they determine; one location
// only: the step is along x of that location (its direction is all there is).
#pragma once

#include <span>

#include "rlw/core/result.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/teaching/teaching_parameters.hpp"

namespace rlw {

/// The predicted sensor tool location T_F_S,p+1 from the seam locations T_F_G,1…p so far (oldest
/// first, at least one) and the sensor's current location T_F_S,p. kInvalidArgument when there
/// are none or the fit is degenerate (locations that coincide).
Result<Pose> polyfitPrediction(std::span<const Pose> seam_locations, const Pose& T_F_S_p,
                               const PolyfitParameters& parameters) noexcept;

}  // namespace rlw
