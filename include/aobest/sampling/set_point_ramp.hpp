#pragma once
// The control of one tree edge: u = ẋ_d, piecewise linear (paper, Sec. V).
// Over `duration_s` the set-point twist ramps linearly from the node's
// set-point twist to `end_twist`, so the commanded velocity is continuous
// across knots (a real impedance controller needs no velocity jumps).

#include "aobest/geometry/pose.hpp"

namespace aobest {

struct SetPointRamp {
    Twist end_twist = Twist::Zero();  ///< set-point twist at the end of the segment [m/s; rad/s]
    double duration_s = 0.0;          ///< > 0, a whole multiple of the dynamics' time step
};

}  // namespace aobest
