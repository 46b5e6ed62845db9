#pragma once
// The control of one tree edge: u = ẋ_d, piecewise linear (paper, Sec. V).
// Over `duration_s` the set-point twist ramps linearly from the node's
// set-point twist to `end_twist`, so the commanded velocity is continuous
// across knots (a real impedance controller needs no velocity jumps).

#include "aobest/assembly/particle_belief.hpp"
#include "aobest/geometry/pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace aobest {

/// How many steps of `dt` make `duration_s`, when it is a positive whole
/// multiple of `dt` (to 1e-9 of the duration, or of 1 s below it); nothing
/// otherwise. The one rule for a segment's length.
[[nodiscard]] inline std::optional<std::size_t> whole_steps(double duration_s, double dt) {
    const double n = std::round(duration_s / dt);
    if (!(n >= 1.0) || !(std::abs(n * dt - duration_s) <= 1e-9 * std::max(1.0, duration_s))) return std::nullopt;
    return static_cast<std::size_t>(n);
}

struct SetPointRamp {
    Twist end_twist = Twist::Zero();  ///< set-point twist at the end of the segment [m/s; rad/s]
    double duration_s = 0.0;          ///< > 0, a whole multiple of the dynamics' time step
};

/// The set point at every time step of one ramp: `out[k]` for k = 0 … steps,
/// `out[0] = start`, time step `dt`. The twist is linear in time; the pose is
/// its trapezoidal integral per step (exact for the linear velocity; the
/// rotation increments compose on the left, in world coordinates). This is
/// THE definition of the commanded motion: the dynamics and the trajectory
/// export both use it.
inline void ramp_set_points(const SetPoint& start, const SetPointRamp& control, std::size_t steps, double dt,
                            std::vector<SetPoint>& out) {
    out.resize(steps + 1);
    out[0] = start;
    const Twist delta = control.end_twist - start.twist;
    for (std::size_t k = 1; k <= steps; ++k) {
        SetPoint& sp = out[k];
        const SetPoint& prev = out[k - 1];
        sp.twist = k == steps ? control.end_twist
                              : (start.twist + delta * (static_cast<double>(k) / static_cast<double>(steps))).eval();
        const Twist mid = 0.5 * (prev.twist + sp.twist);
        sp.pose.position = prev.pose.position + dt * mid.head<3>();
        sp.pose.orientation = (rotation_exp(dt * mid.tail<3>()) * prev.pose.orientation).normalized();
    }
}

}  // namespace aobest
