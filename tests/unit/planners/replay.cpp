#include "support/analytic_fixtures.hpp"
#include "support/same_plan.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace aobest;
using namespace aobest::test;

TEST_CASE("a replay under bounds the plan leaves stops at the segment that leaves them, and names it") {
    const FreeSpaceTask fs;
    auto planner = fs.planner(3);
    Termination stop = Termination::after_iterations(20000);
    const auto plan = planner.plan(stop);
    REQUIRE(plan.solved());
    // The goal is 20 mm along x; these bounds end 10 mm before it.
    AssemblyTask narrower = fs.task;
    narrower.assembly.bounds.max_position_m.x() = 0.01;
    const AnalyticDynamics bounded = make_dynamics(analytic::PlanarBoxEngine(peg_scene()), narrower);
    auto ws = bounded.make_workspace();
    const auto replayed = replay(bounded, plan.beliefs.front(), plan.controls, ws);

    REQUIRE(replayed.left_bounds_segment.has_value());
    CHECK_FALSE(replayed.complete());
    const std::size_t left = *replayed.left_bounds_segment;
    REQUIRE(left < plan.controls.size());
    // Up to that segment the replay is the plan's, after it there is none:
    // not the rest of the plan run from a belief it never reached.
    REQUIRE(replayed.beliefs.size() == left + 1);
    for (std::size_t i = 0; i <= left; ++i) CHECK(bitwise_equal(replayed.beliefs[i], plan.beliefs[i]));
    // Its cost is that of the segments replayed.
    auto ws_in = fs.dynamics.make_workspace();
    const std::vector<SetPointRamp> before(plan.controls.begin(), plan.controls.begin() + static_cast<long>(left));
    CHECK(same_bits(replayed.cost, replay(fs.dynamics, plan.beliefs.front(), before, ws_in).cost));

    const auto whole = replay(fs.dynamics, plan.beliefs.front(), plan.controls, ws_in);
    CHECK(whole.complete());
    CHECK(whole.beliefs.size() == plan.controls.size() + 1);
}
