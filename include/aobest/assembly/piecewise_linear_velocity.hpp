#pragma once
// PiecewiseLinearVelocity: sampleControl of Algorithm 1. Models
// `ControlSampler<PiecewiseLinearVelocity, ParticleBelief, SetPointRamp>`.
//
// Each sample is a ramp to a random end twist: uniform in the ball of radius
// `max_linear_speed_mps` over the free translational axes and, independently,
// in the ball of radius `max_angular_speed_radps` over the free rotational
// axes; with probability `stop_probability` the end twist is zero instead, so
// that the tree holds set points at rest, where a goal can be declared (see
// ParticleGoalBall). Durations are uniform over the whole numbers of time
// steps in [min_duration_s, max_duration_s]. `stop_controls` gives the
// ramp to rest and the hold that B-EST tries near the goal; `hold`, the hold
// of a goal node (BestParams::goal_hold_s).
//
// Steering (models `SteeringSampler`, used by B-EST's directed expansions):
// a target is a mean pose [position; rotation vector] drawn uniformly in the
// set-point bounds over the free axes; `steer` ramps the set-point twist so
// that the set point moves by the belief's offset from the target over a
// randomly drawn duration (the trapezoid of the ramp), within the speed
// limits. Distances weigh rotation by `steer_rotation_length_m`.
//
// Slides (a departure, off by default: `slide_probability`): from a belief
// pressed into contact (the set point at least `slide_press_m` from the mean
// controlled frame, the way the springs push the part), a share of the
// samples keep the press: the linear end twist loses its component along
// the press, so the set point moves along the contact face and the normal
// force stays (a compliant slide). The rotation is drawn as usual.
//
// Fine moves (a departure, off by default: `fine_probability`): a share of
// the samples have their end twist scaled by `fine_scale`. A seat the cloud
// enters only within a few hundredths of a radian (Rail's clip: the whole
// cloud flat on both lips under the torque limit) is a target the full-speed
// ramps, up to 0.1 rad a segment, step over.
//
// Shortcuts (models `ShortcutSampler`, used by Best::refine): a run of
// segments loses its holds and has its zig-zag straightened, with the same
// displacement, durations and end twist.

#include "aobest/assembly/particle_belief.hpp"
#include "aobest/assembly/set_point_ramp.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/geometry/set_point_bounds.hpp"
#include "aobest/sampling/random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aobest {

struct PiecewiseLinearVelocityParams {
    double max_linear_speed_mps = 0.05;    ///< > 0
    double max_angular_speed_radps = 0.5;  ///< > 0
    double min_duration_s = 0.05;          ///< > 0, >= one time step
    double max_duration_s = 0.4;           ///< >= min_duration_s
    double stop_probability = 0.2;         ///< in [0, 1]
    double stop_duration_s = 0.2;          ///< stop controls: ramp to rest over this, > 0
    double settle_duration_s = 0.3;        ///< stop controls: then hold still this long, >= 0
    double steer_rotation_length_m = 0.05;  ///< steering distance: metres per radian, >= 0
    double slide_probability = 0.0;  ///< share of slides from a pressed belief, in [0, 1]; 0 = the paper's controls
    double slide_press_m = 0.002;    ///< least mean spring stretch that counts as pressed, > 0
    double fine_probability = 0.0;   ///< share of fine moves, in [0, 1]; 0 = the paper's controls
    double fine_scale = 0.2;         ///< a fine move's end twist over a drawn one's, in (0, 1]

    /// Most physics steps one segment may take: a segment's set points are
    /// ramped into memory, so a mistyped step (1e-9 s) is refused by name
    /// instead of exhausting it.
    static constexpr double max_steps_per_segment = 1e6;

    /// `step_field` names the time step in errors about it.
    void validate(double time_step_s, const std::string& step_field = "time_step_s") const {
        require_positive("sampler.max_linear_speed_mps", max_linear_speed_mps);
        require_positive("sampler.max_angular_speed_radps", max_angular_speed_radps);
        require_positive("sampler.min_duration_s", min_duration_s);
        require_positive("sampler.max_duration_s", max_duration_s);
        if (max_duration_s < min_duration_s)
            detail::refuse("sampler.max_duration_s", detail::describe(max_duration_s),
                           "must be >= sampler.min_duration_s = " + detail::describe(min_duration_s));
        if (std::floor(max_duration_s / time_step_s + 1e-9) < std::ceil(min_duration_s / time_step_s - 1e-9))
            detail::refuse("sampler.max_duration_s", detail::describe(max_duration_s),
                           "leaves no whole time step of " + detail::describe(time_step_s) + " s in the range");
        require_non_negative("sampler.stop_probability", stop_probability);
        if (stop_probability > 1.0)
            detail::refuse("sampler.stop_probability", detail::describe(stop_probability), "must be <= 1");
        require_positive("sampler.stop_duration_s", stop_duration_s);
        require_non_negative("sampler.settle_duration_s", settle_duration_s);
        require_non_negative("sampler.steer_rotation_length_m", steer_rotation_length_m);
        require_non_negative("sampler.slide_probability", slide_probability);
        if (slide_probability > 1.0)
            detail::refuse("sampler.slide_probability", detail::describe(slide_probability), "must be <= 1");
        require_positive("sampler.slide_press_m", slide_press_m);
        require_non_negative("sampler.fine_probability", fine_probability);
        if (fine_probability > 1.0)
            detail::refuse("sampler.fine_probability", detail::describe(fine_probability), "must be <= 1");
        require_in_left_open("sampler.fine_scale", fine_scale, 0.0, 1.0);
        const double longest = std::max({max_duration_s, stop_duration_s, settle_duration_s});
        if (!(longest / time_step_s <= max_steps_per_segment))
            detail::refuse(step_field, detail::describe(time_step_s),
                           "makes a segment of " + detail::describe(longest) + " s take more than " +
                               detail::describe(max_steps_per_segment) + " steps");
    }
};

/// The paper's random controls from `params`: no slides, no fine moves (with
/// `algorithm1`, Algorithm 1 as written).
[[nodiscard]] inline PiecewiseLinearVelocityParams paper_controls(PiecewiseLinearVelocityParams params) {
    params.slide_probability = 0.0;
    params.fine_probability = 0.0;
    return params;
}

class PiecewiseLinearVelocity {
public:
    /// Samples on the free axes of `dof` (the task's: a sampler has no DoF of
    /// its own to disagree with); `targets`: where `sample_target` draws (it
    /// needs finite position bounds).
    PiecewiseLinearVelocity(const PiecewiseLinearVelocityParams& params, DofProjection dof, double time_step_s,
                            const SetPointBounds& targets = {})
        : params_(params), time_step_s_(time_step_s), free_(free_axes(dof)), targets_(targets) {
        require_positive("time_step_s", time_step_s);
        params.validate(time_step_s);
        targets.validate();
        min_steps_ = static_cast<std::int64_t>(std::ceil(params.min_duration_s / time_step_s - 1e-9));
        min_steps_ = std::max<std::int64_t>(min_steps_, 1);
        max_steps_ = static_cast<std::int64_t>(std::floor(params.max_duration_s / time_step_s + 1e-9));
    }

    [[nodiscard]] SetPointRamp sample(const ParticleBelief& belief, Rng& rng) const {
        SetPointRamp u;
        u.duration_s = sample_duration(rng);
        if (rng.uniform() < params_.stop_probability) return u;
        sample_ball(u.end_twist, 0, params_.max_linear_speed_mps, rng);
        sample_ball(u.end_twist, 3, params_.max_angular_speed_radps, rng);
        if (params_.slide_probability > 0.0 && rng.uniform() < params_.slide_probability) {
            const Vector3 press = free_press(belief);
            if (press.norm() >= params_.slide_press_m) {
                const Vector3 normal = press.normalized();
                u.end_twist.head<3>() -= normal.dot(u.end_twist.head<3>()) * normal;
            }
        }
        if (params_.fine_probability > 0.0 && rng.uniform() < params_.fine_probability) u.end_twist *= params_.fine_scale;
        return u;
    }

    /// The mean, over the alive particles, of the set point's offset from the
    /// frame the controller drives (the way and the length the springs
    /// stretch), on the free translational axes.
    [[nodiscard]] Vector3 free_press(const ParticleBelief& belief) const {
        Vector3 sum = Vector3::Zero();
        std::size_t alive = 0;
        for (std::size_t i = 0; i < belief.particle_count(); ++i) {
            if (!belief.particles[i].alive) continue;
            sum += belief.set_point.pose.position - belief.controlled_frame(i).position;
            ++alive;
        }
        if (alive == 0) return Vector3::Zero();
        for (int a = 0; a < 3; ++a)
            if (!free_[static_cast<std::size_t>(a)]) sum[a] = 0.0;
        return sum / static_cast<double>(alive);
    }

    /// Ramp the set point to rest over `stop_duration_s`, then hold it for
    /// `settle_duration_s` (both rounded to whole time steps).
    [[nodiscard]] std::vector<SetPointRamp> stop_controls(const ParticleBelief& /*belief*/) const {
        std::vector<SetPointRamp> out{{Twist::Zero(), quantised(params_.stop_duration_s)}};
        if (params_.settle_duration_s > 0.0) out.push_back(hold(params_.settle_duration_s));
        return out;
    }

    /// Hold the set point still for `seconds`, rounded to whole time steps
    /// (models `HoldingSampler`). From a set point at rest, as at a goal node,
    /// it stays where it is.
    [[nodiscard]] SetPointRamp hold(double seconds) const {
        require_positive("hold.duration_s", seconds);
        if (!(seconds / time_step_s_ <= PiecewiseLinearVelocityParams::max_steps_per_segment))
            detail::refuse("hold.duration_s", detail::describe(seconds),
                           "takes more than " + detail::describe(PiecewiseLinearVelocityParams::max_steps_per_segment) +
                               " steps of " + detail::describe(time_step_s_) + " s");
        return {Twist::Zero(), quantised(seconds)};
    }

    /// A mean pose drawn uniformly in the target bounds over the free axes
    /// (locked axes are not measured by `distance`). Refuses unbounded targets.
    [[nodiscard]] Vector6 sample_target(Rng& rng) const {
        if (!targets_.finite())
            detail::refuse("bounds.min_position_m", "unbounded", "steering needs finite set-point bounds");
        Vector6 target = Vector6::Zero();
        for (int a = 0; a < 3; ++a)
            if (free_[static_cast<std::size_t>(a)])
                target[a] = rng.uniform(targets_.min_position_m[a], targets_.max_position_m[a]);
        Twist rotation = Twist::Zero();
        sample_ball(rotation, 3, targets_.max_rotation_rad, rng);
        target.tail<3>() = rotation_log(rotation_exp(rotation.tail<3>()) * targets_.reference_orientation);
        return target;
    }

    /// Weighted Euclidean distance over the free axes.
    [[nodiscard]] double distance(const Vector6& a, const Vector6& b) const {
        double d2 = 0.0;
        for (int i = 0; i < 6; ++i) {
            if (!free_[static_cast<std::size_t>(i)]) continue;
            const double w = i < 3 ? 1.0 : params_.steer_rotation_length_m;
            d2 += w * w * (a[i] - b[i]) * (a[i] - b[i]);
        }
        return std::sqrt(d2);
    }

    /// A ramp of random duration whose set point travels the belief's offset
    /// from `target`: the end twist is 2 Δ / T − ẋ_d (the trapezoid), capped
    /// at the speed limits.
    [[nodiscard]] SetPointRamp steer(const ParticleBelief& belief, const Vector6& target, Rng& rng) const {
        SetPointRamp u;
        u.duration_s = sample_duration(rng);
        const Vector6 offset = target - belief.projection();
        for (int i = 0; i < 6; ++i)
            u.end_twist[i] = free_[static_cast<std::size_t>(i)]
                                 ? 2.0 * offset[i] / u.duration_s - belief.set_point.twist[i]
                                 : 0.0;
        cap_norm(u.end_twist, 0, params_.max_linear_speed_mps);
        cap_norm(u.end_twist, 3, params_.max_angular_speed_radps);
        return u;
    }

    /// A shortcut of `run`, the segments after the knot `belief`. First the
    /// holds go (a segment that starts and ends at rest moves the set point
    /// nowhere; it only waits). Then, when two or more segments remain, every
    /// end twist but the last becomes one twist w, so that the set point
    /// travels the same displacement over the same durations d_1 … d_k and
    /// ends with the same twist v_k. A linear ramp's trapezoid is exact, so the
    /// displacement is Σ d_m (v_{m-1} + v_m) / 2 and w is the average of the
    /// inner end twists v_1 … v_{k-1}, each weighted by (d_m + d_{m+1}) / 2;
    /// an average of twists within the speed limits stays within them.
    /// Rotation is straightened the same way: exact about one axis, to first
    /// order about two. Nothing when nothing would change.
    [[nodiscard]] std::optional<std::vector<SetPointRamp>> shortcut(const ParticleBelief& belief,
                                                                    std::span<const SetPointRamp> run) const {
        std::vector<SetPointRamp> moving;
        Twist previous = belief.set_point.twist;
        for (const SetPointRamp& u : run) {
            if (!(previous.isZero(0.0) && u.end_twist.isZero(0.0))) moving.push_back(u);
            previous = u.end_twist;
        }
        bool changed = moving.size() < run.size();
        if (moving.size() < 2) return changed ? std::optional{moving} : std::nullopt;
        Twist weighted = Twist::Zero();
        double weight = 0.0;
        for (std::size_t m = 0; m + 1 < moving.size(); ++m) {
            const double held = 0.5 * (moving[m].duration_s + moving[m + 1].duration_s);
            weighted += held * moving[m].end_twist;
            weight += held;
        }
        const Twist straight = weighted / weight;
        for (std::size_t m = 0; m + 1 < moving.size(); ++m) {
            changed = changed || moving[m].end_twist != straight;
            moving[m].end_twist = straight;
        }
        return changed ? std::optional{moving} : std::nullopt;
    }

    [[nodiscard]] const PiecewiseLinearVelocityParams& params() const noexcept { return params_; }

private:
    // `s` in whole time steps, at least one.
    [[nodiscard]] double quantised(double s) const { return std::max(1.0, std::round(s / time_step_s_)) * time_step_s_; }

    [[nodiscard]] double sample_duration(Rng& rng) const {
        const auto span = static_cast<std::uint64_t>(max_steps_ - min_steps_ + 1);
        return static_cast<double>(min_steps_ + static_cast<std::int64_t>(rng.below(span))) * time_step_s_;
    }

    static void cap_norm(Twist& twist, int first, double limit) {
        const double norm = twist.segment<3>(first).norm();
        if (norm > limit) twist.segment<3>(first) *= limit / norm;
    }

    // Uniform in the ball of `radius` over the free axes among first..first+2,
    // by rejection from the enclosing cube.
    void sample_ball(Twist& twist, int first, double radius, Rng& rng) const {
        bool any_free = false;
        for (int a = first; a < first + 3; ++a) any_free = any_free || free_[static_cast<std::size_t>(a)];
        if (!any_free) return;
        for (;;) {
            double norm2 = 0.0;
            for (int a = first; a < first + 3; ++a) {
                twist[a] = free_[static_cast<std::size_t>(a)] ? rng.uniform(-1.0, 1.0) : 0.0;
                norm2 += twist[a] * twist[a];
            }
            if (norm2 <= 1.0) break;
        }
        twist.segment<3>(first) *= radius;
    }

    PiecewiseLinearVelocityParams params_;
    double time_step_s_;
    AxisMask free_;
    SetPointBounds targets_;
    std::int64_t min_steps_ = 1;
    std::int64_t max_steps_ = 1;
};

}  // namespace aobest
