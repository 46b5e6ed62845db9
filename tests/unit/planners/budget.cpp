// The planners stop within one expansion of their wall-clock budget, even
// when an expansion is slow: a fake engine that sleeps in every segment
// makes the expansion time known, and the planners must return no later
// than the budget plus that one expansion (plus scheduling slack).
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <chrono>
#include <thread>

using namespace aobest;
using namespace aobest::test;

namespace {

constexpr auto expansion = std::chrono::milliseconds(80);
constexpr double expansion_s = 0.080;
constexpr double budget_s = 0.4;
// The planners' own work between expansions (a handful of analytic steps)
// and the scheduler's wake-up lag, well under an expansion.
constexpr double slack_s = 0.5 * expansion_s;

/// The free-space dynamics, every segment taking `expansion` longer.
struct SlowDynamics {
    using belief_type = AnalyticDynamics::belief_type;
    using control_type = AnalyticDynamics::control_type;
    using workspace_type = AnalyticDynamics::workspace_type;

    AnalyticDynamics inner;

    [[nodiscard]] workspace_type make_workspace() const { return inner.make_workspace(); }
    SegmentOutcome propagate(const belief_type& from, const control_type& control, belief_type& to,
                             workspace_type& workspace) const {
        std::this_thread::sleep_for(expansion);
        return inner.propagate(from, control, to, workspace);
    }
    [[nodiscard]] double duration(const control_type& control) const { return inner.duration(control); }
};
static_assert(DynamicsBackend<SlowDynamics>);

auto slow_planner(const FreeSpaceTask& fs, std::uint64_t seed) {
    const AssemblyTask& t = fs.task;
    // A goal far outside the bounds: no plan is found, the budget ends the search.
    GoalBallParams unreachable = t.goal;
    unreachable.goal.position = Vector3(1.0, 0.0, 1.0);
    return make_best(SlowDynamics{fs.dynamics}, ParticleGoalBall(unreachable),
                     PiecewiseLinearVelocity(t.sampler, t.dof, fs.dynamics.time_step(), t.assembly.bounds),
                     GridCellMap6(t.cell_size()), t.start_belief(4, seed), t.planner, seed);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("B-EST returns within one expansion of its time budget when expansions are slow") {
    const FreeSpaceTask fs;
    auto planner = slow_planner(fs, 3);
    const auto start = std::chrono::steady_clock::now();
    Termination stop = Termination::after_seconds(budget_s);
    const auto plan = planner.plan(stop);
    const double elapsed = seconds_since(start);
    CHECK_FALSE(plan.solved());
    CHECK(planner.iterations() >= 2);  // it did expand: the budget, not an error, ended it
    CHECK(elapsed >= budget_s);
    CHECK(elapsed <= budget_s + expansion_s + slack_s);
}

TEST_CASE("AO-B-EST returns within one expansion of its time budget when expansions are slow") {
    const FreeSpaceTask fs;
    auto planner = slow_planner(fs, 5);
    const auto start = std::chrono::steady_clock::now();
    Termination stop = Termination::after_seconds(budget_s);
    const auto result = ao_x(planner, stop);
    const double elapsed = seconds_since(start);
    CHECK_FALSE(result.solved());
    CHECK(elapsed >= budget_s);
    CHECK(elapsed <= budget_s + expansion_s + slack_s);
}
