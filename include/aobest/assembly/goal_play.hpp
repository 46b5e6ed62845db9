#pragma once
// The play at the goal, checked before planning: the part placed at the goal
// pose, how far it can move along each free axis of the scene's DoF
// projection (geometry/dof.hpp), each way, before it overlaps the
// environment; and what that play means for the goal ball
// (assembly/particle_goal_ball.hpp). Generic over `ContactEngine` (it needs
// `make_world`, `reset_body` and `penetration_depth` only) or any overlap
// measure of the part at a pose.
//
// Why: compliant motion ends with the particles at rest against the
// environment. Where a wall lets the part rest farther from the goal than the
// ball's radius, the particles that come to rest on it lie outside the ball,
// and a plan can reach the goal only by stopping short of the wall by chance
// (a hole looser than the ball). The planner would spend its
// budget finding that out.
//
// The rule. Along a free axis, one way, the wall is at distance d: the
// farthest displacement from the goal at which the part does not yet overlap
// (found by bisection to `GoalPlaySearch::position_resolution_m`, or
// `rotation_resolution_rad`; a rotation's d is its angle times
// goal.rotation_length_m, as in the pose distance of geometry/pose.hpp). No
// overlap within the search range: that way is open, nothing to rest on. A
// particle at rest against a wall is d from the goal, and the ball holds
// distances < radius_m. A plan ends pressing the particles against some wall
// of each axis, so an axis warns when none of its walls lies within the
// ball: when its nearer wall (its only one, for an axis open one way) has
// d >= radius_m - ε, ε the resolution in metres. A play equal to the radius
// warns (a 10 mm peg in a 12 mm hole, with a 1 mm ball). A goal on a seat
// does not, whatever the room on the seat's other side: Rail-3D's fuse rises
// 1 mm off its lips before the hook stops it, Puzzle's key 6.5 mm out of its
// pocket before it meets the plate, and a plan presses them onto the seat.
// When also d >= approach_radius_m - ε, those particles are not even near
// the goal (`ParticleGoalBall::near`), and the warning says so. One warning
// per axis, with its figures and what to change.

#include "aobest/assembly/contact_engine.hpp"
#include "aobest/assembly/particle_goal_ball.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/geometry/pose.hpp"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace aobest {

/// How far the part moves from the goal along one free axis before it
/// overlaps the environment, each way.
struct AxisPlay {
    int axis = 0;  ///< the twist component: 0-2 along x, y, z (m); 3-5 about x, y, z (rad, world axes)
    /// The free displacement towards -axis and +axis (m or rad, >= 0);
    /// +infinity: open, no overlap within the search range.
    double minus = 0.0;
    double plus = 0.0;

    [[nodiscard]] bool rotation() const noexcept { return axis >= 3; }
};

/// How the play is searched for.
struct GoalPlaySearch {
    /// The search range: this many times goal.approach_radius_m (a rotation:
    /// the angle whose pose distance that is, at most π/2), > 0.
    double range_factor = 3.0;
    double position_resolution_m = 1e-6;   ///< the bisection's end, > 0
    double rotation_resolution_rad = 1e-4; ///< the bisection's end, > 0
    /// Overlapping: deeper than at the goal itself by more than this (m);
    /// a part resting on its seat at the goal touches it.
    double overlap_m = 1e-6;

    void validate() const {
        require_positive("range_factor", range_factor);
        require_positive("position_resolution_m", position_resolution_m);
        require_positive("rotation_resolution_rad", rotation_resolution_rad);
        require_non_negative("overlap_m", overlap_m);
    }
};

/// The play at the goal, and what it means for the goal ball.
struct GoalPlay {
    std::vector<AxisPlay> axes;         ///< the free axes of the projection, in twist order
    std::vector<std::string> warnings;  ///< sentences with the figures and what to change; empty: none
};

namespace detail {

// "x", "about y": an axis as the warnings name it.
[[nodiscard]] inline std::string axis_name(int axis) {
    static const char* const names[] = {"x", "y", "z"};
    return axis < 3 ? std::string("along ") + names[axis] : std::string("about ") + names[axis - 3];
}

[[nodiscard]] inline std::string millimetres(double m) {
    char text[48];
    std::snprintf(text, sizeof text, "%.2f mm", 1e3 * m);
    return text;
}

[[nodiscard]] inline std::string radians(double rad) {
    char text[48];
    std::snprintf(text, sizeof text, "%.4f rad", rad);
    return text;
}

// The search step along one axis: half the goal ball, so that no wall
// within the ball is stepped over by a part thicker than that.
[[nodiscard]] inline double play_step(bool rotation, const GoalBallParams& goal, double range) {
    if (!rotation) return std::min(goal.radius_m / 2.0, range);
    return goal.rotation_length_m > 0.0 ? std::min(goal.radius_m / 2.0 / goal.rotation_length_m, range) : range / 16.0;
}

}  // namespace detail

/// An overlap measure of the part: `depth(pose)`, its deepest overlap with
/// the environment (m) placed at `pose`, 0 when apart.
template <class F>
concept OverlapMeasure = std::invocable<F&, const Pose&> && std::convertible_to<std::invoke_result_t<F&, const Pose&>, double>;

/// The play at `goal.goal` along each free axis of `dof`, measured by
/// `depth`. Each way is stepped outward from the goal (half the goal ball a
/// step) up to the search range, and the first overlap found is bisected to
/// the resolution. Deterministic.
template <OverlapMeasure Depth>
[[nodiscard]] std::vector<AxisPlay> measure_goal_play(Depth&& depth, const GoalBallParams& goal, DofProjection dof,
                                                      const GoalPlaySearch& search = {}) {
    search.validate();
    goal.validate();
    auto depth_at = [&](int axis, double displacement) {
        Pose pose = goal.goal;
        Vector3 direction = Vector3::Zero();
        direction[axis % 3] = displacement;
        if (axis < 3)
            pose.position += direction;
        else
            pose.orientation = (rotation_exp(direction) * pose.orientation).normalized();
        return static_cast<double>(depth(pose));
    };
    const double resting = depth_at(0, 0.0);
    const double range_m = search.range_factor * goal.approach_radius_m;
    const double range_rad = goal.rotation_length_m > 0.0
                                 ? std::min(range_m / goal.rotation_length_m, std::numbers::pi / 2.0)
                                 : std::numbers::pi / 2.0;
    auto free_way = [&](int axis, double sign) {
        const bool rotation = axis >= 3;
        const double range = rotation ? range_rad : range_m;
        const double step = detail::play_step(rotation, goal, range);
        const double resolution = rotation ? search.rotation_resolution_rad : search.position_resolution_m;
        auto overlaps = [&](double t) { return depth_at(axis, sign * t) > resting + search.overlap_m; };
        double free = 0.0;
        for (std::size_t k = 1;; ++k) {
            const double t = std::min(static_cast<double>(k) * step, range);
            if (overlaps(t)) {
                double hi = t;
                while (hi - free > resolution) {
                    const double mid = 0.5 * (free + hi);
                    (overlaps(mid) ? hi : free) = mid;
                }
                return free;
            }
            free = t;
            if (t >= range) return std::numeric_limits<double>::infinity();
        }
    };
    std::vector<AxisPlay> play;
    const AxisMask axes = free_axes(dof);
    for (int a = 0; a < 6; ++a)
        if (axes[static_cast<std::size_t>(a)]) play.push_back({a, free_way(a, -1.0), free_way(a, +1.0)});
    return play;
}

/// As above, on `engine` (its part and environment), by its
/// `penetration_depth`, in a world of its own: it may run beside planning.
template <ContactEngine Engine>
[[nodiscard]] std::vector<AxisPlay> measure_goal_play(const Engine& engine, const GoalBallParams& goal, DofProjection dof,
                                                      const GoalPlaySearch& search = {}) {
    auto world = engine.make_world(1);
    world.set_enabled(0, true);
    return measure_goal_play(
        [&world](const Pose& pose) {
            world.reset_body(0, pose, Twist::Zero());
            return static_cast<double>(world.penetration_depth(0));
        },
        goal, dof, search);
}

/// The warnings of the rule above for `play` and the goal ball `goal`.
[[nodiscard]] inline std::vector<std::string> goal_play_warnings(const std::vector<AxisPlay>& play,
                                                                 const GoalBallParams& goal,
                                                                 const GoalPlaySearch& search = {}) {
    using detail::millimetres;
    std::vector<std::string> warnings;
    for (const AxisPlay& p : play) {
        // In metres of pose distance; a rotation through rotation_length_m.
        const double length = p.rotation() ? goal.rotation_length_m : 1.0;
        const double epsilon = p.rotation() ? search.rotation_resolution_rad * length : search.position_resolution_m;
        const bool minus_open = std::isinf(p.minus), plus_open = std::isinf(p.plus);
        if (minus_open && plus_open) continue;
        // The nearer wall: a particle pressed onto it is as close as one at rest can be.
        const double nearest = (minus_open ? p.plus : plus_open ? p.minus : std::min(p.minus, p.plus)) * length;
        if (nearest < goal.radius_m - epsilon) continue;
        const bool not_near = nearest >= goal.approach_radius_m - epsilon;
        const std::string axis = detail::axis_name(p.axis);
        auto figure = [&](double d) { return p.rotation() ? detail::radians(d) : millimetres(d); };
        std::string text;
        if (!minus_open && !plus_open) {
            text = "the part has " + figure(p.minus + p.plus) + " of play at the goal " + axis + " (-" +
                   figure(p.minus) + "/+" + figure(p.plus) + ")";
        } else {
            const char* bounded = minus_open ? "+" : "-";
            const char* open = minus_open ? "-" : "+";
            text = "the part meets a wall " + figure(minus_open ? p.plus : p.minus) + " from the goal " + axis +
                   " towards " + bounded + " and is free towards " + open;
        }
        if (p.rotation())
            text += ", " + millimetres(nearest) + " of pose distance at goal.rotation_length_m = " +
                    detail::describe(goal.rotation_length_m) + " m";
        text += not_near ? ", the goal ball is " + millimetres(goal.radius_m) + " and the approach radius " +
                               millimetres(goal.approach_radius_m) + ": particles at rest against "
                         : ", the goal ball is " + millimetres(goal.radius_m) + ": particles at rest against ";
        text += !minus_open && !plus_open ? "either wall lie outside " : "that wall lie outside ";
        text += not_near ? "both, not even near the goal; make goal.radius_m and goal.approach_radius_m larger than "
                         : "it; make goal.radius_m larger than ";
        text += millimetres(nearest);
        if (p.rotation())
            text += ", goal.rotation_length_m smaller than " + detail::describe(goal.radius_m / (nearest / length)) + " m";
        text += !minus_open && !plus_open ? " or the fit tighter"
                                          : (p.rotation() ? " or turn goal.rotation_rad against the wall"
                                                          : " or move goal.position_m onto the wall");
        warnings.push_back(std::move(text));
    }
    return warnings;
}

/// The play at the goal of `goal` on `on` (a ContactEngine, or an
/// OverlapMeasure such as the boxes' own `part_overlap_depth`), and its
/// warnings.
template <class On>
    requires ContactEngine<std::remove_cvref_t<On>> || OverlapMeasure<On>
[[nodiscard]] GoalPlay check_goal_play(On&& on, const GoalBallParams& goal, DofProjection dof,
                                       const GoalPlaySearch& search = {}) {
    GoalPlay out;
    out.axes = measure_goal_play(std::forward<On>(on), goal, dof, search);
    out.warnings = goal_play_warnings(out.axes, goal, search);
    return out;
}

}  // namespace aobest
