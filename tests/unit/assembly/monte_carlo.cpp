#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

using namespace aobest;
using namespace aobest::test;

namespace {

// The peg hangs 10 mm above a floor (half-length 25 mm); the plan drives the
// set point 40 mm down, pressing the peg onto the floor with about 30 N,
// lifts it back and waits: every rollout ends where it started, at rest.
constexpr double floor_top_m = -0.035;

std::vector<SetPointRamp> press_and_lift() {
    Twist down = Twist::Zero();
    down[2] = -0.2;
    Twist up = Twist::Zero();
    up[2] = 0.2;
    return {{down, 0.2}, hold(0.2), {up, 0.2}, hold(0.2), hold(0.6)};
}

StartDistribution hanging_peg() {
    return {{Vector3::Zero(), Eigen::Quaterniond::Identity()}, GraspNoise{}, DofProjection::planar3, {}};
}

ParticleGoalBall back_at_start() {
    GoalBallParams goal;
    goal.radius_m = 0.02;
    goal.approach_radius_m = 0.02;
    return ParticleGoalBall(goal);
}

AnalyticDynamics with_force_limit(double max_force_N) {
    AssemblyParams params;
    params.limits = {max_force_N, 1e3};
    return {analytic::PlanarBoxEngine(peg_scene(floor_top_m)), params};
}

EvaluationResult evaluate(const AnalyticDynamics& dynamics, EvaluationSemantics semantics) {
    auto workspace = dynamics.make_workspace();
    return evaluate_plan(dynamics, press_and_lift(), hanging_peg(), back_at_start(), 40, 7, workspace, semantics);
}

}  // namespace

TEST_CASE("Monte-Carlo readings: with a limit no rollout reaches, strict and as executed agree") {
    const AnalyticDynamics dynamics = with_force_limit(1e3);
    const EvaluationResult strict = evaluate(dynamics, EvaluationSemantics::strict);
    const EvaluationResult both = evaluate(dynamics, EvaluationSemantics::both);
    const EvaluationResult executed = evaluate(dynamics, EvaluationSemantics::as_executed);
    CHECK(strict.over_limit == 0);
    CHECK(both.over_limit == 0);
    CHECK(strict.successes == 40);
    CHECK(both.successes == strict.successes);
    CHECK(both.successes_as_executed == strict.successes);
    CHECK(executed.successes_as_executed == strict.successes);
    CHECK(both.success_rate() == both.success_rate_as_executed());
    CHECK(std::isnan(strict.success_rate_as_executed()));
    CHECK(std::isnan(executed.success_rate()));
    REQUIRE(both.records.size() == 40);
    for (std::size_t i = 0; i < 40; ++i) {
        const RolloutRecord& r = both.records[i];
        // The press reaches the floor: every peak is a real contact force.
        CHECK(r.peak.force_N > 10.0);
        CHECK(r.peak.force_N < 1e3);
        CHECK_FALSE(r.over_limit_segment);
        CHECK(r.assembled);
        CHECK(r.at_rest);
        CHECK(r.goal_distance_m < 0.02);
        // Each record keeps its rollout's grasp, the same under every reading.
        CHECK(pose_distance(r.grasp_error, strict.records[i].grasp_error, 1.0) == 0.0);
        // Strict alone keeps no peaks.
        CHECK(strict.records[i].peak.force_N == 0.0);
    }
}

TEST_CASE("Monte-Carlo readings: a limit between the rollouts' peaks fails exactly those above it strictly") {
    const EvaluationResult unlimited = evaluate(with_force_limit(1e3), EvaluationSemantics::as_executed);
    std::vector<double> forces;
    for (const RolloutRecord& r : unlimited.records) forces.push_back(r.peak.force_N);
    std::sort(forces.begin(), forces.end());
    REQUIRE(forces[14] < forces[15]);
    // 15 rollouts stay under the limit, 25 pass it on the way down.
    const AnalyticDynamics dynamics = with_force_limit(0.5 * (forces[14] + forces[15]));

    const EvaluationResult strict = evaluate(dynamics, EvaluationSemantics::strict);
    const EvaluationResult both = evaluate(dynamics, EvaluationSemantics::both);
    CHECK(strict.over_limit == 25);
    CHECK(strict.successes == 15);
    // One as-executed run gives the strict reading of the removal semantics exactly.
    CHECK(both.over_limit == strict.over_limit);
    CHECK(both.successes == strict.successes);
    // As executed, the parts pressed too hard still end back at the start, at rest.
    CHECK(both.successes_as_executed == 40);
    // The motion as executed does not depend on the limit; the strict
    // reading removes each rollout over it in the same segment either way:
    // the first, which presses the part onto the floor.
    REQUIRE(both.records.size() == unlimited.records.size());
    for (std::size_t i = 0; i < both.records.size(); ++i) {
        CHECK(both.records[i].peak.force_N == unlimited.records[i].peak.force_N);
        CHECK(both.records[i].peak.torque_Nm == unlimited.records[i].peak.torque_Nm);
        CHECK(both.records[i].over_limit_segment == strict.records[i].over_limit_segment);
        if (both.records[i].over_limit_segment) CHECK(*both.records[i].over_limit_segment <= 1);
    }
}

TEST_CASE("Monte-Carlo readings: the workspace goes back to the paper's model after an evaluation") {
    const AnalyticDynamics dynamics = with_force_limit(5.0);
    auto workspace = dynamics.make_workspace();
    (void)evaluate_plan(dynamics, press_and_lift(), hanging_peg(), back_at_start(), 8, 7, workspace,
                        EvaluationSemantics::as_executed);
    CHECK(workspace.peaks().empty());
    Rng rng(3);
    const ParticleBelief start =
        sample_start_belief(hanging_peg().set_point, GraspNoise{}, DofProjection::planar3, 8, rng);
    ParticleBelief pressed, next = start;
    for (const SetPointRamp& u : press_and_lift()) {
        dynamics.propagate(next, u, pressed, workspace);
        std::swap(next, pressed);
    }
    // Planning after it removes at the 5 N limit again.
    CHECK(next.alive_count() == 0);
}

TEST_CASE("Monte-Carlo: a plan whose set point leaves the bounds fails every rollout there, under both readings") {
    // The press goes 20 mm down, then 20 mm more while the set point holds
    // its speed: past a floor of the bounds 30 mm down, in segment 1.
    AssemblyParams params;
    params.limits = {1e3, 1e3};
    params.bounds.min_position_m = Vector3(-1.0, -1.0, -0.03);
    const AnalyticDynamics bounded(analytic::PlanarBoxEngine(peg_scene(floor_top_m)), params);
    const EvaluationResult both = evaluate(bounded, EvaluationSemantics::both);
    // Skipping the segment would leave the peg hanging at the start at rest,
    // where the lift and the waits after it keep it: a success, but not a
    // run of the plan.
    CHECK(both.successes == 0);
    CHECK(both.successes_as_executed == 0);
    CHECK(both.out_of_bounds == 40);
    CHECK(both.over_limit == 0);
    REQUIRE(both.records.size() == 40);
    for (const RolloutRecord& r : both.records) {
        CHECK(r.out_of_bounds_segment == std::optional<std::size_t>(1));
        CHECK_FALSE(r.assembled);
        CHECK_FALSE(r.succeeded(EvaluationSemantics::strict));
        CHECK_FALSE(r.succeeded(EvaluationSemantics::as_executed));
    }
    const EvaluationResult strict = evaluate(bounded, EvaluationSemantics::strict);
    CHECK(strict.successes == 0);
    CHECK(strict.out_of_bounds == 40);
    // In bounds, nothing is out of them.
    CHECK(evaluate(with_force_limit(1e3), EvaluationSemantics::both).out_of_bounds == 0);
}
