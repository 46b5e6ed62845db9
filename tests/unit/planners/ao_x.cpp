#include "support/analytic_fixtures.hpp"
#include "support/same_plan.hpp"

#include <doctest/doctest.h>

using namespace aobest;
using namespace aobest::test;

TEST_CASE("AO-x: the best cost never rises across rounds, with tree reuse and with restarts") {
    const FreeSpaceTask fs;
    for (const bool reuse : {true, false}) {
        CAPTURE(reuse);
        auto planner = fs.planner(3);
        Termination stop = Termination::after_iterations(30000);
        std::vector<Progress> reported;
        stop.on_progress([&](const Progress& p) { reported.push_back(p); }, 0.0);
        const auto result = ao_x(planner, stop, AoxParams{.reuse_tree = reuse});
        REQUIRE(result.solved());
        REQUIRE(result.rounds >= 2);
        REQUIRE(result.cost_history.size() == result.rounds);
        for (std::size_t i = 1; i < result.cost_history.size(); ++i) {
            CHECK(result.cost_history[i].best_cost < result.cost_history[i - 1].best_cost);
            CHECK(result.cost_history[i].elapsed_s >= result.cost_history[i - 1].elapsed_s);
            CHECK(result.cost_history[i].iterations > result.cost_history[i - 1].iterations);
        }
        CHECK(result.best.cost == result.cost_history.back().best_cost);
        CHECK(ParticleGoalBall(fs.task.goal).contains(result.best.beliefs.back()));
        // The progress callback saw every improvement.
        CHECK(reported.back().best_cost == result.best.cost);
        CHECK(reported.back().iterations <= 30000);
    }
}

TEST_CASE("AO-x is deterministic under an iteration budget") {
    const FreeSpaceTask fs;
    auto run = [&] {
        auto planner = fs.planner(13);
        Termination stop = Termination::after_iterations(4000);
        return ao_x(planner, stop);
    };
    const auto a = run();
    const auto b = run();
    REQUIRE(a.cost_history.size() == b.cost_history.size());
    for (std::size_t i = 0; i < a.cost_history.size(); ++i) {
        CHECK(a.cost_history[i].best_cost == b.cost_history[i].best_cost);
        CHECK(a.cost_history[i].iterations == b.cost_history[i].iterations);
    }
}

TEST_CASE("AO-x returns unsolved when the first round finds nothing") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(1);
    Termination stop = Termination::after_iterations(2);
    const auto result = ao_x(planner, stop);
    CHECK_FALSE(result.solved());
    CHECK(result.rounds == 0);
    CHECK(result.cost_history.empty());
}

TEST_CASE("refine shortcuts a solution through the tree: never dearer, often cheaper, and it replays bit for bit") {
    const FreeSpaceTask fs;
    std::size_t cheaper = 0;
    for (const std::uint64_t seed : {3U, 5U, 7U, 11U}) {
        CAPTURE(seed);
        auto planner = fs.planner(seed);
        Termination stop = Termination::after_iterations(30000);
        const auto first = planner.plan(stop);
        REQUIRE(first.solved());
        const auto refined = planner.refine(stop, 40);
        REQUIRE(refined.solved());
        CHECK(refined.cost <= first.cost);
        cheaper += refined.cost < first.cost ? 1U : 0U;
        CHECK(ParticleGoalBall(fs.task.goal).contains(refined.beliefs.back()));
        for (const auto& b : refined.beliefs) CHECK(b.alive_count() == 4);
        // Every replayed segment is an expansion, counted under isValid.
        CHECK(refined.iterations > first.iterations);
        CHECK(planner.stats().tried() == planner.iterations());
        CHECK(refined.nodes == planner.node_count());
        auto ws = fs.dynamics.make_workspace();
        const auto replayed = replay(fs.dynamics, refined.beliefs.front(), refined.controls, ws);
        REQUIRE(replayed.beliefs.size() == refined.beliefs.size());
        for (std::size_t i = 0; i < refined.beliefs.size(); ++i)
            CHECK(bitwise_equal(replayed.beliefs[i], refined.beliefs[i]));
        CHECK(same_bits(replayed.cost, refined.cost));
        // After a prune there is no solution left to refine.
        planner.prune_above(refined.cost);
        CHECK_FALSE(planner.refine(stop, 40).solved());
    }
    CHECK(cheaper >= 2);
}

TEST_CASE("AO-x with shortcuts: the best cost never rises, each entry is a solution, and the seed fixes it") {
    const FreeSpaceTask fs;
    auto run = [&] {
        auto planner = fs.planner(3);
        Termination stop = Termination::after_iterations(20000);
        return ao_x(planner, stop, AoxParams{.shortcut_trials = 30});
    };
    const auto result = run();
    REQUIRE(result.solved());
    REQUIRE(result.cost_history.size() > result.rounds);  // some shortcut held
    for (std::size_t i = 1; i < result.cost_history.size(); ++i)
        CHECK(result.cost_history[i].best_cost < result.cost_history[i - 1].best_cost);
    CHECK(result.best.cost == result.cost_history.back().best_cost);
    CHECK(ParticleGoalBall(fs.task.goal).contains(result.best.beliefs.back()));
    const auto again = run();
    REQUIRE(again.cost_history.size() == result.cost_history.size());
    CHECK(same_plan(again.best, result.best));
}
