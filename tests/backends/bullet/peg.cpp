// Peg-3D from its shipped scene file, planned on Bullet: the plan replays bit
// for bit and does not depend on the number of threads.
#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"
#include "support/same_plan.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace aobest;
using aobest::test::same_bits;

namespace {

using BulletDynamics = AssemblyDynamics<bullet::BulletEngine>;

struct PegScene {
    SceneFile file = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json");

    PlanningDynamics<bullet::BulletEngine> dynamics =
        make_planning_dynamics(bullet::BulletEngine(bullet::scene_from(file)), file.task);

    /// B-EST on `threads` threads; batches of `batch` expansions.
    [[nodiscard]] auto plan(std::uint64_t seed, std::size_t threads = 1, std::size_t batch = 1) const {
        AssemblyTask task = file.task;
        task.planner.threads = threads;
        task.planner.batch_size = batch;
        auto planner = make_best(dynamics, task, task.start_belief(10, seed), seed);
        Termination stop = Termination::after_iterations(6000);
        return planner.plan(stop);
    }
};

}  // namespace

TEST_CASE("Peg-3D on Bullet: a B-EST plan replays to its stored beliefs bit for bit") {
    const PegScene peg;
    const auto plan = peg.plan(5);
    REQUIRE(plan.solved());
    auto workspace = peg.dynamics.make_workspace();
    const auto replayed = replay(peg.dynamics, plan.beliefs.front(), plan.controls, workspace);
    REQUIRE(replayed.beliefs.size() == plan.beliefs.size());
    for (std::size_t i = 0; i < plan.beliefs.size(); ++i) {
        CAPTURE(i);
        CHECK(bitwise_equal(replayed.beliefs[i], plan.beliefs[i]));
    }
    CHECK(same_bits(replayed.cost, plan.cost));
    CHECK(ParticleGoalBall(peg.file.task.goal).contains(replayed.beliefs.back()));
}

TEST_CASE("Peg-3D on Bullet: one seed gives the same plan with 1 and with 2 threads, batched or not") {
    const PegScene peg;
    for (const std::size_t batch : {std::size_t{1}, std::size_t{4}}) {
        CAPTURE(batch);
        const auto one = peg.plan(6, 1, batch);
        const auto two = peg.plan(6, 2, batch);
        REQUIRE(one.solved());
        REQUIRE(two.solved());
        CHECK(one.iterations == two.iterations);
        CHECK(same_bits(one.cost, two.cost));
        REQUIRE(one.beliefs.size() == two.beliefs.size());
        for (std::size_t i = 0; i < one.beliefs.size(); ++i) {
            CAPTURE(i);
            CHECK(bitwise_equal(one.beliefs[i], two.beliefs[i]));
        }
    }
}
