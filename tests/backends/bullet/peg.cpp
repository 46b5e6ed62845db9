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

    [[nodiscard]] BulletDynamics dynamics(std::size_t threads) const {
        AssemblyParams params = file.task.assembly;
        params.threads = threads;
        return {bullet::BulletEngine(bullet::scene_from(file)), params};
    }

    [[nodiscard]] auto plan(const BulletDynamics& dynamics, std::uint64_t seed) const {
        auto planner = make_best(dynamics, file.task, file.task.start_belief(10, seed), seed);
        Termination stop = Termination::after_iterations(6000);
        return planner.plan(stop);
    }
};

}  // namespace

TEST_CASE("Peg-3D on Bullet: a B-EST plan replays to its stored beliefs bit for bit") {
    const PegScene peg;
    const BulletDynamics dynamics = peg.dynamics(1);
    const auto plan = peg.plan(dynamics, 5);
    REQUIRE(plan.solved());
    auto workspace = dynamics.make_workspace();
    const auto replayed = replay(dynamics, plan.beliefs.front(), plan.controls, workspace);
    REQUIRE(replayed.beliefs.size() == plan.beliefs.size());
    for (std::size_t i = 0; i < plan.beliefs.size(); ++i) {
        CAPTURE(i);
        CHECK(bitwise_equal(replayed.beliefs[i], plan.beliefs[i]));
    }
    CHECK(same_bits(replayed.cost, plan.cost));
    CHECK(ParticleGoalBall(peg.file.task.goal).contains(replayed.beliefs.back()));
}

TEST_CASE("Peg-3D on Bullet: one seed gives the same plan with 1 and with 2 threads") {
    const PegScene peg;
    const auto one = peg.plan(peg.dynamics(1), 6);
    const auto two = peg.plan(peg.dynamics(2), 6);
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
