#pragma once
// ParticleGoalBall: the end-game region of the paper (Sec. V),
// 𝒢 = { beliefs with at least a γ-fraction of the N particles in
//       B_r = { x_o : d(x_o, x_goal) < r } },
// with d the pose distance of geometry/pose.hpp. Models
// `GoalRegion<ParticleGoalBall, ParticleBelief>`.
//
// A goal test on a moving snapshot is a trap: a cloud sweeping through the
// ball passes and then drifts out. So the test also requires rest: the set
// point's twist and each counted particle's twist below the rest speeds.
// Then the plan ends with the robot at rest and the parts where they stay.
// Removed particles count as outside (the fraction is of all N).

#include "aobest/assembly/particle_belief.hpp"
#include "aobest/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace aobest {

struct GoalBallParams {
    Pose goal;                            ///< nominal object pose at the goal
    double radius_m = 0.001;              ///< r, > 0
    double rotation_length_m = 0.02;      ///< converts rad into m in d(·), >= 0
    double fraction = 1.0;                ///< γ in (0, 1]
    double rest_speed_mps = 0.005;        ///< > 0; linear speed counted as rest
    double rest_angular_speed_radps = 0.05;  ///< > 0; angular speed counted as rest
    double approach_radius_m = 0.005;     ///< `near`: enough particles this close (> radius_m)
    /// `target`: the goal pose moved this far along `approach`, >= 0 m: goal
    /// steering aims past the seat, so that the springs press the part into it
    double steer_press_m = 0.005;
    /// unit direction the part comes to the goal from (AssemblyTask: start to
    /// goal), or zero; `target`'s press is along it
    Vector3 approach = Vector3::Zero();
    /// `target`: the goal orientation turned on this far, >= 0 rad, about
    /// `approach_rotation`: a seat that takes the part flat wants the set
    /// point turned past flat, so that every grasp's spring turns its part
    /// onto the seat (Rail's clip: the grasps' tilts differ by 0.03 rad)
    double steer_press_rad = 0.0;
    /// unit axis the part turns about on its way to the goal (AssemblyTask:
    /// start to goal, world frame), or zero
    Vector3 approach_rotation = Vector3::Zero();

    void validate() const {
        require_finite_entries("goal.pose.position", goal.position);
        require_finite_entries("goal.pose.orientation", goal.orientation.coeffs());
        require_positive("goal.radius_m", radius_m);
        require_non_negative("goal.rotation_length_m", rotation_length_m);
        require_in_left_open("goal.fraction", fraction, 0.0, 1.0);
        require_positive("goal.rest_speed_mps", rest_speed_mps);
        require_positive("goal.rest_angular_speed_radps", rest_angular_speed_radps);
        require_non_negative("goal.steer_press_m", steer_press_m);
        require_non_negative("goal.steer_press_rad", steer_press_rad);
        require_finite_entries("goal.approach", approach);
        require_finite_entries("goal.approach_rotation", approach_rotation);
        if (!(approach_radius_m >= radius_m))
            detail::refuse("goal.approach_radius_m", detail::describe(approach_radius_m),
                           "must be >= goal.radius_m = " + detail::describe(radius_m));
    }
};

class ParticleGoalBall {
public:
    explicit ParticleGoalBall(const GoalBallParams& params) : params_(params) { params.validate(); }

    /// One particle is alive, at rest and inside the ball.
    [[nodiscard]] bool reached(const Particle& p) const {
        return p.alive && at_rest(p.twist) && distance(p) < params_.radius_m;
    }

    /// d(x_o, x_goal) of one particle's object, alive or not (m).
    [[nodiscard]] double distance(const Particle& p) const {
        return pose_distance(p.pose, params_.goal, params_.rotation_length_m);
    }

    /// Within the rest speeds.
    [[nodiscard]] bool at_rest(const Twist& t) const {
        return t.head<3>().norm() <= params_.rest_speed_mps && t.tail<3>().norm() <= params_.rest_angular_speed_radps;
    }

    [[nodiscard]] bool contains(const ParticleBelief& belief) const {
        if (!at_rest(belief.set_point.twist)) return false;
        std::size_t inside = 0;
        for (const auto& p : belief.particles) inside += reached(p) ? 1U : 0U;
        return inside >= required(belief.particle_count());
    }

    /// Enough alive particles within the approach radius, moving or not:
    /// stopping here may reach the goal (models `ApproachableGoal`).
    [[nodiscard]] bool near(const ParticleBelief& belief) const {
        std::size_t close = 0;
        for (const auto& p : belief.particles)
            close += p.alive && pose_distance(p.pose, params_.goal, params_.rotation_length_m) < params_.approach_radius_m
                         ? 1U
                         : 0U;
        return close >= required(belief.particle_count());
    }

    /// The distance within which the required share of the particles lies
    /// (removed particles are infinitely far): below `radius_m` the belief is
    /// in the goal but for rest (models `GuidedGoal`).
    [[nodiscard]] double distance(const ParticleBelief& belief) const {
        std::vector<double> d;
        d.reserve(belief.particle_count());
        for (const auto& p : belief.particles)
            d.push_back(p.alive ? pose_distance(p.pose, params_.goal, params_.rotation_length_m)
                                : std::numeric_limits<double>::infinity());
        if (d.empty()) return std::numeric_limits<double>::infinity();
        const auto k = d.begin() + static_cast<std::ptrdiff_t>(required(d.size()) - 1);
        std::nth_element(d.begin(), k, d.end());
        return *k;
    }

    /// The mean pose to steer toward (models `TargetGoal`): the goal pose,
    /// pressed `steer_press_m` along the approach and turned `steer_press_rad`
    /// on about the approach's axis, as [position; rotation vector].
    [[nodiscard]] Vector6 target() const {
        const Eigen::Quaterniond past = rotation_exp(params_.steer_press_rad * params_.approach_rotation);
        Vector6 out;
        out << params_.goal.position + params_.steer_press_m * params_.approach,
            rotation_log(past * params_.goal.orientation);
        return out;
    }

    /// The least number of the N particles that must reach the ball.
    [[nodiscard]] std::size_t required(std::size_t n) const {
        const auto k = static_cast<std::size_t>(std::ceil(params_.fraction * static_cast<double>(n) - 1e-9));
        return k == 0 ? 1 : k;
    }

    [[nodiscard]] const GoalBallParams& params() const noexcept { return params_; }

private:
    GoalBallParams params_;
};

}  // namespace aobest
