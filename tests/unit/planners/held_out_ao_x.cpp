#include "support/analytic_fixtures.hpp"
#include "support/same_plan.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

using namespace aobest;
using namespace aobest::test;

TEST_CASE("AO-x with the held-out check: when every candidate passes, it is AO-x") {
    const FreeSpaceTask fs;
    for (const bool reuse : {true, false}) {
        CAPTURE(reuse);
        auto plain = fs.planner(3);
        Termination plain_stop = Termination::after_iterations(30000);
        const auto expected = ao_x(plain, plain_stop, AoxParams{.reuse_tree = reuse});
        REQUIRE(expected.rounds >= 2);

        auto checked = fs.planner(3);
        Termination stop = Termination::after_iterations(30000);
        std::size_t calls = 0;
        const auto result = ao_x_held_out(
            checked, stop,
            [&](const auto&) {
                ++calls;
                return 1.0;
            },
            HeldOutRule{.min_success = 0.95}, AoxParams{.reuse_tree = reuse});
        REQUIRE(result.solved());
        CHECK(result.passed);
        CHECK(result.best_success == 1.0);
        CHECK(result.rounds == expected.rounds);
        CHECK(result.candidates == calls);
        CHECK(result.candidates == expected.rounds);
        REQUIRE(result.cost_history.size() == expected.cost_history.size());
        for (std::size_t i = 0; i < result.cost_history.size(); ++i) {
            CHECK(result.cost_history[i].best_cost == expected.cost_history[i].best_cost);
            CHECK(result.cost_history[i].iterations == expected.cost_history[i].iterations);
        }
        CHECK(same_plan(result.best, expected.best));
    }
}

TEST_CASE("AO-x with the held-out check: a cheaper candidate that fails is not kept, and the tree restarts") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(7);
    Termination stop = Termination::after_iterations(30000);
    // The first candidate passes, the second does not, then all pass.
    std::vector<double> costs;
    std::size_t restarts = 0;
    const auto result = ao_x_held_out(
        planner, stop,
        [&](const auto& plan) {
            costs.push_back(plan.cost);
            return costs.size() == 2 ? 0.5 : 1.0;
        },
        HeldOutRule{.min_success = 0.95},
        [&](const auto& rejected) {
            ++restarts;
            CHECK(rejected.cost == costs.at(1));
            planner.restart();
            CHECK(planner.node_count() == 1);
        });
    REQUIRE(result.passed);
    REQUIRE(costs.size() >= 3);
    CHECK(restarts == 1);
    CHECK(result.candidates == costs.size());
    CHECK(result.rounds == costs.size() - 1);
    // The rejected candidate was cheaper than the first, and the one after it
    // was searched for under the first's bound, not the rejected one's.
    CHECK(costs[1] < costs[0]);
    CHECK(costs[2] < costs[0]);
    for (const Progress& p : result.cost_history) CHECK(p.best_cost != costs[1]);
    CHECK(result.cost_history.front().best_cost == costs[0]);
    CHECK(result.cost_history[1].best_cost == costs[2]);
    for (std::size_t i = 1; i < result.cost_history.size(); ++i)
        CHECK(result.cost_history[i].best_cost < result.cost_history[i - 1].best_cost);
    CHECK(result.best.cost == *std::min_element(costs.begin() + 2, costs.end()));
    CHECK(ParticleGoalBall(fs.task.goal).contains(result.best.beliefs.back()));
}

TEST_CASE("AO-x with the held-out check: when none passes, the best-ranked candidate and no later round") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(7);
    Termination stop = Termination::after_iterations(20000);
    std::size_t k = 0;
    std::vector<double> costs;
    const auto result = ao_x_held_out(
        planner, stop,
        [&](const auto& plan) {
            costs.push_back(plan.cost);
            return k++ == 1 ? 0.9 : 0.5;
        },
        HeldOutRule{.min_success = 0.95});
    REQUIRE(result.solved());
    REQUIRE(result.candidates >= 3);
    CHECK_FALSE(result.passed);
    CHECK(result.best_success == 0.9);
    CHECK(result.best.cost == costs.at(1));
    CHECK(result.rounds == 1);
    REQUIRE(result.cost_history.size() == 1);
    CHECK(result.cost_history.front().best_cost == costs.at(1));
}

TEST_CASE("AO-x with the held-out check refuses shortcuts, a bad rule and a success outside [0, 1]") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(3);
    Termination stop = Termination::after_iterations(20000);
    auto one = [](const auto&) { return 1.0; };
    CHECK_THROWS_WITH_AS(ao_x_held_out(planner, stop, one, HeldOutRule{}, AoxParams{.shortcut_trials = 4}),
                         doctest::Contains("aox.shortcut_trials"), InvalidInput);
    CHECK_THROWS_WITH_AS(ao_x_held_out(planner, stop, one, HeldOutRule{.min_success = 0.0}),
                         doctest::Contains("held_out.min_success"), InvalidInput);
    std::size_t k = 0;
    CHECK_THROWS_WITH_AS(ao_x_held_out(planner, stop, [&](const auto&) { return k++ == 0 ? 1.0 : 1.5; },
                                       HeldOutRule{}),
                         doctest::Contains("held-out success"), InvalidInput);
}
