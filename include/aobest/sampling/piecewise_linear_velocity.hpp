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
// ramp to rest and the hold that B-EST tries near the goal.

#include "aobest/belief/particle_belief.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/sampling/random.hpp"
#include "aobest/sampling/set_point_ramp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
    DofProjection dof = DofProjection::planar3;

    void validate(double time_step_s) const {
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
    }
};

class PiecewiseLinearVelocity {
public:
    PiecewiseLinearVelocity(const PiecewiseLinearVelocityParams& params, double time_step_s)
        : params_(params), time_step_s_(time_step_s), free_(free_axes(params.dof)) {
        require_positive("time_step_s", time_step_s);
        params.validate(time_step_s);
        min_steps_ = static_cast<std::int64_t>(std::ceil(params.min_duration_s / time_step_s - 1e-9));
        min_steps_ = std::max<std::int64_t>(min_steps_, 1);
        max_steps_ = static_cast<std::int64_t>(std::floor(params.max_duration_s / time_step_s + 1e-9));
    }

    [[nodiscard]] SetPointRamp sample(const ParticleBelief& /*belief*/, Rng& rng) const {
        SetPointRamp u;
        const auto span = static_cast<std::uint64_t>(max_steps_ - min_steps_ + 1);
        u.duration_s = static_cast<double>(min_steps_ + static_cast<std::int64_t>(rng.below(span))) * time_step_s_;
        if (rng.uniform() < params_.stop_probability) return u;
        sample_ball(u.end_twist, 0, params_.max_linear_speed_mps, rng);
        sample_ball(u.end_twist, 3, params_.max_angular_speed_radps, rng);
        return u;
    }

    /// Ramp the set point to rest over `stop_duration_s`, then hold it for
    /// `settle_duration_s` (both rounded to whole time steps).
    [[nodiscard]] std::vector<SetPointRamp> stop_controls(const ParticleBelief& /*belief*/) const {
        auto quantised = [&](double s) { return std::max(1.0, std::round(s / time_step_s_)) * time_step_s_; };
        std::vector<SetPointRamp> out{{Twist::Zero(), quantised(params_.stop_duration_s)}};
        if (params_.settle_duration_s > 0.0) out.push_back({Twist::Zero(), quantised(params_.settle_duration_s)});
        return out;
    }

    [[nodiscard]] const PiecewiseLinearVelocityParams& params() const noexcept { return params_; }

private:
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
    std::int64_t min_steps_ = 1;
    std::int64_t max_steps_ = 1;
};

}  // namespace aobest
