// Peg-3D from its shipped scene file on Simbody: propagation replays bit for
// bit, does not depend on the number of threads, and meshes are refused.
#include "aobest/aobest.hpp"
#include "aobest/backends/simbody/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"

#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

using namespace aobest;

namespace {

using SimbodyDynamics = AssemblyDynamics<simbody::SimbodyEngine>;

SceneFile peg_file(const std::string& name = "peg-3d") {
    return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json");
}

SimbodyDynamics dynamics(const SceneFile& file, std::size_t threads) {
    AssemblyParams params = file.task.assembly;
    params.threads = threads;
    return {simbody::SimbodyEngine(simbody::scene_from(file)), params};
}

// Down onto the block beside the hole, then sideways over it: contact,
// sliding and, for some grasps, the drop into the hole.
std::vector<SetPointRamp> press_and_slide() {
    Twist down = Twist::Zero(), across = Twist::Zero();
    down[2] = -0.05;
    across[0] = 0.02;
    return {{down, 0.3}, {Twist::Zero(), 0.1}, {across, 0.3}, {Twist::Zero(), 0.2}};
}

std::vector<ParticleBelief> propagate_all(const SimbodyDynamics& dyn, const ParticleBelief& start,
                                          const std::vector<SetPointRamp>& controls) {
    auto ws = dyn.make_workspace();
    std::vector<ParticleBelief> beliefs{start};
    for (const SetPointRamp& u : controls) {
        ParticleBelief next;
        dyn.propagate(beliefs.back(), u, next, ws);
        beliefs.push_back(next);
    }
    return beliefs;
}

}  // namespace

TEST_CASE("Peg-3D on Simbody: propagated beliefs replay bit for bit, with 1 and with 2 threads") {
    const SceneFile file = peg_file();
    AssemblyTask task = file.task;
    task.start.position.x() -= 0.008;  // beside the hole
    const ParticleBelief start = task.start_belief(10, 4);
    const auto one = dynamics(file, 1);
    const auto beliefs = propagate_all(one, start, press_and_slide());
    double lowest = 1.0;
    for (const Particle& p : beliefs.back().particles) lowest = std::min(lowest, p.pose.position.z());
    MESSAGE("lowest particle centre after the slide: ", lowest * 1e3, " mm");

    auto ws = one.make_workspace();
    const auto replayed = replay(one, start, press_and_slide(), ws);
    REQUIRE(replayed.beliefs.size() == beliefs.size());
    for (std::size_t i = 0; i < beliefs.size(); ++i) {
        CAPTURE(i);
        CHECK(bitwise_equal(replayed.beliefs[i], beliefs[i]));
    }
    const auto two = propagate_all(dynamics(file, 2), start, press_and_slide());
    for (std::size_t i = 0; i < beliefs.size(); ++i) {
        CAPTURE(i);
        CHECK(bitwise_equal(two[i], beliefs[i]));
    }
}

TEST_CASE("Peg-5D on Simbody: the FreeLine body never spins about its own axis") {
    const SceneFile file = peg_file("peg-5d");
    const auto dyn = dynamics(file, 1);
    const auto beliefs = propagate_all(dyn, file.task.start_belief(4, 2), press_and_slide());
    for (const Particle& p : beliefs.back().particles) {
        const Vector3 own = p.pose.orientation.conjugate() * p.twist.tail<3>();
        CHECK(std::abs(own.z()) < 1e-12);
    }
}

TEST_CASE("The Simbody scene of a scene file refuses meshes, naming the field") {
    const SceneFile meshes = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/peg-3d-mesh.json");
    CHECK_THROWS_WITH_AS((void)simbody::scene_from(meshes), doctest::Contains("meshes"), InvalidInput);
}

TEST_CASE("The Simbody scene of a scene file refuses contact spread, which its bodies cannot take") {
    SceneFile file = peg_file();
    const SimbodyDynamics model = dynamics(file, 1);
    ParticleBelief b = file.task.start_belief(2, 1);
    file.task.contact_spread.friction = Bounds{0.2, 0.4};
    CHECK_THROWS_WITH_AS((void)simbody::scene_from(file), doctest::Contains("contact_spread"), InvalidInput);
    // A belief asking for its own contact is refused by the model too, naming the particle.
    auto traits = *b.traits;
    traits[1].material.friction = 0.35;
    b.traits = std::make_shared<const std::vector<ParticleTraits>>(traits);
    auto ws = model.make_workspace();
    ParticleBelief next;
    CHECK_THROWS_WITH_AS(model.propagate(b, SetPointRamp{Twist::Zero(), 0.01}, next, ws),
                         doctest::Contains("belief.traits[1].material"), InvalidInput);
}
