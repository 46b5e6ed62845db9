#pragma once
// Small analytic-backend set-ups shared by the tests.

#include "aobest/aobest.hpp"


namespace aobest::test {

using AnalyticDynamics = AssemblyDynamics<analytic::PlanarBoxEngine>;
using AnalyticPlanning = PlanningDynamics<analytic::PlanarBoxEngine>;

/// A 10 x 50 mm peg with the default driven-body inertia, with one floor box
/// whose top face is at z = floor_top_m (far below by default: free space).
inline analytic::PlanarBoxScene peg_scene(double floor_top_m = -1.0) {
    analytic::PlanarBoxScene scene;
    scene.object_half_extents = {0.005, 0.025};
    scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
    scene.obstacles = {{{0.0, floor_top_m - 0.05}, {0.5, 0.05}}};
    return scene;
}

inline AnalyticDynamics peg_dynamics(double floor_top_m = -1.0, std::size_t threads = 1) {
    AssemblyParams params;
    params.threads = threads;
    return {analytic::PlanarBoxEngine(peg_scene(floor_top_m)), params};
}

/// A set point at `position` at rest, controls of zero end twist.
inline SetPointRamp hold(double duration_s) { return SetPointRamp{Twist::Zero(), duration_s}; }

}  // namespace aobest::test

namespace aobest::test {

/// A quick task in free space: move a 4-particle belief with small grasp
/// noise 20 mm sideways and 10 mm down, and come to rest there.
struct FreeSpaceTask {
    AssemblyTask task;
    AnalyticPlanning dynamics;  ///< no margins: it plans and judges alike

    FreeSpaceTask()
        : task(make_task()), dynamics(make_planning_dynamics(analytic::PlanarBoxEngine(peg_scene()), task)) {}

    [[nodiscard]] AssemblyBest<AnalyticPlanning> planner(std::uint64_t seed, std::size_t particles = 4) const {
        return make_best(dynamics, task, task.start_belief(particles, seed), seed);
    }

private:
    static AssemblyTask make_task() {
        AssemblyTask t;
        t.name = "free-space";
        t.goal.goal.position = Vector3(0.02, 0.0, -0.01);
        t.goal.radius_m = 0.003;
        t.goal.rest_speed_mps = 0.01;
        t.noise.translation_sigma_m = 0.0003;
        t.noise.rotation_sigma_rad = 0.002;
        t.sampler.max_duration_s = 0.3;
        t.assembly.bounds.min_position_m = Vector3(-0.03, -1.0, -0.03);
        t.assembly.bounds.max_position_m = Vector3(0.04, 1.0, 0.02);
        return t;
    }
};

}  // namespace aobest::test
