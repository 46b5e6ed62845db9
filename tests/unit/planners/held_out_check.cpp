#include "support/analytic_fixtures.hpp"
#include "support/same_plan.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace aobest;
using namespace aobest::test;

TEST_CASE("Held-out check: a first candidate that passes is the plain B-EST plan") {
    const FreeSpaceTask fs;
    auto plain = fs.planner(5);
    Termination plain_stop = Termination::after_iterations(20000);
    const auto expected = plain.plan(plain_stop);
    REQUIRE(expected.solved());

    auto checked = fs.planner(5);
    Termination stop = Termination::after_iterations(20000);
    const auto result = plan_until_held_out_success(checked, stop, [](const auto&) { return 1.0; }, 0.95);
    REQUIRE(result.solved());
    CHECK(result.passed);
    CHECK(result.candidates == 1);
    CHECK(result.best_success == 1.0);
    CHECK(same_plan(result.best, expected));
}

TEST_CASE("Held-out check: a failed candidate restarts the tree, and the best candidate is kept") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(7);
    Termination stop = Termination::after_iterations(40000);
    // Scores the candidates 0.5, 0.9, 0.7, then 1.0: the fourth passes.
    const std::vector<double> scores{0.5, 0.9, 0.7, 1.0};
    std::vector<std::vector<SetPointRamp>> checked;
    const auto result = plan_until_held_out_success(
        planner, stop,
        [&](const auto& plan) {
            checked.push_back(plan.controls);
            return scores.at(checked.size() - 1);
        },
        0.95);
    REQUIRE(result.solved());
    CHECK(result.passed);
    CHECK(result.candidates == 4);
    CHECK(result.best_success == 1.0);
    CHECK(same_controls(result.best.controls, checked.back()));
    for (std::size_t i = 1; i < checked.size(); ++i) CHECK_FALSE(same_controls(checked[i], checked[i - 1]));
    CHECK(ParticleGoalBall(fs.task.goal).contains(result.best.beliefs.back()));

    SUBCASE("no candidate passes: the best held-out success is returned, not the last") {
        auto again = fs.planner(7);
        Termination budget = Termination::after_iterations(40000);
        std::size_t k = 0;
        std::vector<double> costs;
        const auto kept = plan_until_held_out_success(
            again, budget,
            [&](const auto& plan) {
                costs.push_back(plan.cost);
                return k++ == 1 ? 0.9 : 0.5;
            },
            0.95);
        REQUIRE(kept.solved());
        REQUIRE(kept.candidates >= 3);
        CHECK_FALSE(kept.passed);
        CHECK(kept.best_success == 0.9);
        CHECK(kept.best.cost == costs.at(1));
    }
}

TEST_CASE("Held-out check refuses a bad threshold and a success outside [0, 1]") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(3);
    Termination stop = Termination::after_iterations(20000);
    auto one = [](const auto&) { return 1.0; };
    CHECK_THROWS_WITH_AS(plan_until_held_out_success(planner, stop, one, std::nan("")),
                         doctest::Contains("held_out.min_success"), InvalidInput);
    CHECK_THROWS_WITH_AS(plan_until_held_out_success(planner, stop, one, 1.5), doctest::Contains("1.5"),
                         InvalidInput);
    CHECK_THROWS_WITH_AS(plan_until_held_out_success(planner, stop, [](const auto&) { return std::nan(""); }, 0.9),
                         doctest::Contains("held-out success"), InvalidInput);
}

TEST_CASE("Held-out check with a confidence: a candidate passes on the Wilson lower bound, not the raw rate") {
    // 48 of 50: raw rate 0.96, one-sided 95 % Wilson lower bound 0.886.
    CHECK(wilson_lower_bound(0.96, 50, 1.645) == doctest::Approx(0.886).epsilon(0.002));
    CHECK(wilson_lower_bound(1.0, 50, 1.645) == doctest::Approx(0.9487).epsilon(0.002));
    CHECK(wilson_lower_bound(0.7, 10, 0.0) == 0.7);
    CHECK(wilson_lower_bound(0.0, 10, 1.645) == 0.0);
    const FreeSpaceTask fs;
    const std::vector<double> scores{0.96, 1.0};
    for (const double z : {0.0, 1.645}) {
        CAPTURE(z);
        auto planner = fs.planner(7);
        Termination stop = Termination::after_iterations(40000);
        std::size_t k = 0;
        const auto result = plan_until_held_out_success(
            planner, stop, [&](const auto&) { return scores.at(k++); },
            HeldOutRule{.min_success = 0.9, .z = z, .trials = 50});
        REQUIRE(result.passed);
        // The raw rate passes 48 of 50 at once; the bound asks for the second.
        CHECK(result.candidates == (z == 0.0 ? 1U : 2U));
        CHECK(result.best_success == scores.at(result.candidates - 1));
    }
    auto planner = fs.planner(3);
    Termination stop = Termination::after_iterations(100);
    CHECK_THROWS_WITH_AS(plan_until_held_out_success(planner, stop, [](const auto&) { return 1.0; },
                                                     HeldOutRule{.min_success = 0.9, .z = 1.645, .trials = 0}),
                         doctest::Contains("held_out.trials"), InvalidInput);
}

TEST_CASE("Held-out check: a rejected candidate's restart may plan from another belief") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(7);
    const ParticleBelief first_start = planner.start();
    // The second tree plans with the grasps of another draw.
    const ParticleBelief other = fs.task.start_belief(4, 99);
    Termination stop = Termination::after_iterations(40000);
    std::size_t k = 0, restarts = 0;
    std::vector<const void*> roots;  // the traits table each candidate was planned with
    const auto result = plan_until_held_out_success(
        planner, stop,
        [&](const auto& plan) {
            roots.push_back(plan.beliefs.front().traits.get());
            return k++ == 0 ? 0.5 : 1.0;
        },
        HeldOutRule{.min_success = 0.95},
        [&](const auto& rejected) {
            ++restarts;
            CHECK(rejected.beliefs.front().traits == first_start.traits);
            planner.restart(other);
        });
    REQUIRE(result.passed);
    CHECK(result.candidates == 2);
    CHECK(restarts == 1);  // after the rejected candidate only
    REQUIRE(roots.size() == 2);
    CHECK(roots[0] == first_start.traits.get());
    CHECK(roots[1] == other.traits.get());
    CHECK(planner.tree()[0].belief.traits == other.traits);
    CHECK(bitwise_equal(result.best.beliefs.front(), other));
    CHECK(ParticleGoalBall(fs.task.goal).contains(result.best.beliefs.back()));

    ParticleBelief empty;
    CHECK_THROWS_WITH_AS(planner.restart(empty), doctest::Contains("start.particles"), InvalidInput);
}
