// The replay a plan's page shows (examples/benchmark_harness/plan_trace.hpp) is the
// planner's and the evaluation's own: the planning particles end where
// replay() puts them, and each fresh grasp ends as evaluate_plan says.
#include "plan_trace.hpp"

#include <aobest/backends/analytic/toy_peg.hpp>

#include <doctest/doctest.h>

using namespace aobest;
using namespace aobest::bench;

namespace {

// Down onto the toy's hole block and a rest: some grasps pass the wrench limit on its top face.
std::vector<SetPointRamp> press_down() {
    Twist down = Twist::Zero();
    down[2] = -0.04;
    return {{down, 0.6}, {down, 0.6}, {Twist::Zero(), 0.4}, {Twist::Zero(), 0.3}};
}

}  // namespace

TEST_CASE("the planning cloud is traced as replay() propagates it, sampled at the rate, the end included") {
    const analytic::ToyPeg toy = analytic::toy_peg();
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const auto controls = press_down();
    const ParticleBelief start = toy.task.start_belief(6, /*seed=*/3);
    auto workspace = dynamics.make_workspace();
    const auto knots = replay(dynamics, start, controls, workspace).beliefs;
    const CloudTrace trace = trace_cloud(dynamics, start, controls, 200.0, /*as_executed=*/false);
    REQUIRE(trace.poses.size() == 381);  // 1.9 s at 200 Hz, both ends included
    CHECK(trace.times_s.back() == doctest::Approx(1.9));
    for (std::size_t i = 0; i < start.particle_count(); ++i) {
        CHECK(trace.poses.front()[i].position == start.particles[i].pose.position);
        CHECK(trace.poses.back()[i].position == knots.back().particles[i].pose.position);
        CHECK(trace.end.particles[i].alive == knots.back().particles[i].alive);
        CHECK(trace.removed_at[i].has_value() == !knots.back().particles[i].alive);
    }
    CHECK(trace.spring_work_J.front() == 0.0);
    CHECK(trace.spring_work_J.back() > 0.0);
}

TEST_CASE("fresh grasps end, under both readings, as evaluate_plan says") {
    const analytic::ToyPeg toy = analytic::toy_peg();
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const auto controls = press_down();
    constexpr std::size_t grasps = 30;
    auto workspace = dynamics.make_workspace();
    const EvaluationResult evaluation = evaluate_plan(dynamics, controls, toy.task.start_distribution(),
                                                      ParticleGoalBall(toy.task.goal), grasps, 11, workspace);
    const FreshTrace fresh = trace_fresh_grasps(dynamics, toy.task, controls, grasps, 11, 200.0);
    REQUIRE(fresh.strict.size() == grasps);
    std::size_t over_limit = 0;
    for (std::size_t i = 0; i < grasps; ++i) {
        const RolloutRecord& r = evaluation.records[i];
        CHECK((fresh.strict[i] == GraspOutcome::over_limit) == r.over_limit_segment.has_value());
        CHECK((fresh.strict[i] == GraspOutcome::success) == (r.assembled && !r.over_limit_segment));
        CHECK((fresh.as_executed[i] == GraspOutcome::success) == r.assembled);
        over_limit += r.over_limit_segment ? 1U : 0U;
    }
    CHECK(over_limit > 0);           // the press shows the strict reading,
    CHECK(over_limit < grasps);      // and not only it
}

TEST_CASE("a plan that leaves the bounds is traced up to that segment, and its fresh grasps fail there") {
    analytic::ToyPeg toy = analytic::toy_peg();
    // The press takes the set point from 40 mm to 28 mm, then to 4 mm: below
    // this floor of the bounds in its second segment.
    toy.task.assembly.bounds.min_position_m.z() = 0.02;
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const auto controls = press_down();
    constexpr std::size_t grasps = 10;
    auto workspace = dynamics.make_workspace();
    const EvaluationResult evaluation = evaluate_plan(dynamics, controls, toy.task.start_distribution(),
                                                      ParticleGoalBall(toy.task.goal), grasps, 11, workspace);
    const FreshTrace fresh = trace_fresh_grasps(dynamics, toy.task, controls, grasps, 11, 200.0);
    CHECK(fresh.cloud.left_bounds_segment == std::optional<std::size_t>(1));
    // The first segment's 0.6 s at 200 Hz, and its end, where the second starts and stops.
    REQUIRE(fresh.cloud.poses.size() == 121);
    CHECK(fresh.cloud.times_s.back() == doctest::Approx(0.6));
    for (std::size_t i = 0; i < grasps; ++i)
        CHECK(fresh.cloud.poses.back()[i].position == fresh.cloud.end.particles[i].pose.position);
    REQUIRE(fresh.strict.size() == grasps);
    for (std::size_t i = 0; i < grasps; ++i) {
        CHECK(fresh.strict[i] == GraspOutcome::out_of_bounds);
        CHECK(fresh.as_executed[i] == GraspOutcome::out_of_bounds);
        CHECK(evaluation.records[i].out_of_bounds_segment == fresh.cloud.left_bounds_segment);
    }
}
