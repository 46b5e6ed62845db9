#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

using namespace aobest;
using namespace aobest::test;

TEST_CASE("toy peg: the start distribution is collision-free") {
    const auto toy = analytic::toy_peg();
    const AnalyticDynamics dyn(analytic::PlanarBoxEngine(toy.scene), toy.task.assembly);
    for (std::uint64_t seed = 0; seed < 20; ++seed) CHECK_NOTHROW(dyn.check_start(toy.task.start_belief(10, seed)));
}

namespace {

// Plans the toy peg with `particles` (1: standard EST, the nominal grasp)
// and returns the plan's success rate on 100 fresh rollouts.
double rollout_success(std::size_t particles, std::uint64_t seed) {
    const auto toy = analytic::toy_peg();
    const auto dyn = make_planning_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    auto planner = make_best(dyn, toy.task, toy.task.start_belief(particles, seed, particles == 1), seed);
    Termination stop = Termination::after_iterations(60000);
    const auto plan = planner.plan(stop);
    REQUIRE(plan.solved());
    auto ws = dyn.make_workspace();
    return evaluate_plan(dyn, plan.controls, toy.task.start_distribution(), ParticleGoalBall(toy.task.goal), 100,
                         Rng::derive_seed(seed, 99), ws)
        .success_rate();
}

}  // namespace

TEST_CASE("toy peg: B-EST plans (N = 10) succeed on fresh grasps far more often than EST plans") {
    double est = 0.0, best = 0.0;
    constexpr std::uint64_t seeds[] = {1, 2, 3};
    for (const auto seed : seeds) {
        est += rollout_success(1, seed) / 3.0;
        best += rollout_success(10, seed) / 3.0;
    }
    MESSAGE("mean rollout success: EST ", est, ", B-EST ", best);
    CHECK(est < 0.7);
    CHECK(best > est + 0.2);
}
