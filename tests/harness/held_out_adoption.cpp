// The held-out adoption as a query runs it (examples/harness/query.hpp): the
// grasps a rejected candidate failed are the ones the next tree plans with,
// and each candidate is checked on held-out grasps of its own.
#include "query.hpp"

#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <set>

using namespace aobest;
using namespace aobest::bench;

TEST_CASE("a query with adoption plans its next tree with the grasps the last candidate failed") {
    const test::FreeSpaceTask fs;
    // Five sigmas out along x (0.3 mm), where no drawn grasp is, and still inside the 3 mm goal ball.
    const std::vector<Pose> failing{{Vector3(0.0015, 0.0, 0.0), rotation_exp(Vector3::Zero())},
                                    {Vector3(-0.0015, 0.0, 0.0), rotation_exp(Vector3::Zero())}};
    std::set<std::uint64_t> seeds;
    std::size_t checks = 0;
    QueryOptions options;
    options.planner = PlannerKind::best;
    options.particles = 4;
    options.time_s = 600.0;
    options.iterations = 40000;
    options.held_out = 5;
    options.held_out_min_success = 0.9;
    // The first candidate fails the two grasps above and passes the rest; the second passes all.
    options.check_with = [&](const std::vector<SetPointRamp>&, std::size_t rollouts, std::uint64_t seed,
                             EvaluationSemantics semantics) {
        seeds.insert(seed);
        EvaluationResult r;
        r.semantics = semantics;
        r.rollouts = rollouts;
        r.records.resize(rollouts);
        for (std::size_t i = 0; i < rollouts; ++i) {
            const bool fails = checks == 0 && i < failing.size();
            r.records[i].grasp_error = fails ? failing[i] : Pose{};
            r.records[i].assembled = !fails;
            r.successes += fails ? 0U : 1U;
        }
        ++checks;
        return r;
    };

    SUBCASE("adopting two: the second tree carries both failures, in place of its two grasps nearest the nominal") {
        options.held_out_adopt = 2;
        const QueryRecord record = run_query(fs.dynamics, fs.task, options, 7, {});
        REQUIRE(record.solved);
        CHECK(record.candidates == 2);
        CHECK(record.held_out_passed);
        CHECK(seeds.size() == 2);  // each candidate its own held-out grasps
        const ParticleBelief drawn = fs.task.start_belief(4, 7);
        const auto expected = adopt_grasps(*drawn.traits, failing, fs.task.noise, fs.task.dof, 2);
        REQUIRE(record.planning_grasps.size() == 4);
        std::size_t adopted = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            CHECK(record.planning_grasps[i].position == expected[i].grasp_error.position);
            adopted += record.planning_grasps[i].position != drawn.grasp_error(i).position ? 1U : 0U;
        }
        CHECK(adopted == 2);
    }
    SUBCASE("without adoption: the same belief, the same held-out grasps") {
        const QueryRecord record = run_query(fs.dynamics, fs.task, options, 7, {});
        REQUIRE(record.solved);
        CHECK(record.candidates == 2);
        CHECK(seeds.size() == 1);
        const ParticleBelief drawn = fs.task.start_belief(4, 7);
        for (std::size_t i = 0; i < 4; ++i) CHECK(record.planning_grasps[i].position == drawn.grasp_error(i).position);
    }
}
