#include "support/analytic_fixtures.hpp"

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
