// A body's result in a Bullet world depends on nothing but the body: not on
// the threads (the bodies beside it), and not on whether the narrow phase of
// far pairs is skipped (far_pair_culling.hpp). Checked bit for bit on parts
// made of several boxes, whose contacts Bullet's own solver order left to
// the history of the whole world (ordered_contact_world.hpp: Puzzle-3D's
// tree differed between one thread and two).
#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace aobest;

namespace {

SceneFile shipped(const std::string& name) { return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json"); }

// A stiff spring-damper pulling a body of `mass` at (pose, twist) to `target`.
Wrench spring_to(const Pose& target, const Pose& pose, const Twist& twist, double mass) {
    const double stiffness = 1000.0, torsion = 60.0;
    Wrench w;
    w.head<3>() = stiffness * (target.position - pose.position) - 2.0 * std::sqrt(stiffness * mass) * twist.head<3>();
    w.tail<3>() = torsion * rotation_log(target.orientation * pose.orientation.inverse()) - 0.05 * twist.tail<3>();
    return w;
}

void append_state(const bullet::BulletWorld& world, std::size_t k, std::vector<double>& trace) {
    const Pose pose = world.body_pose(k);
    const Twist twist = world.body_twist(k);
    trace.insert(trace.end(), pose.position.data(), pose.position.data() + 3);
    trace.insert(trace.end(), pose.orientation.coeffs().data(), pose.orientation.coeffs().data() + 4);
    trace.insert(trace.end(), twist.data(), twist.data() + 6);
}

// The one body of `world` pulled to `target` for `steps` steps: its state
// after each step appended to `trace`; whether it touched the environment.
bool pull(bullet::BulletWorld& world, const bullet::BulletEngine& engine, const Pose& target, std::size_t steps,
          std::vector<double>& trace) {
    std::vector<ContactPoint> contacts;
    bool touched = false;
    for (std::size_t s = 0; s < steps; ++s) {
        world.apply_wrench(0, spring_to(target, world.body_pose(0), world.body_twist(0), engine.body_inertia().mass_kg));
        world.step();
        world.contacts(0, contacts);
        touched = touched || !contacts.empty();
        append_state(world, 0, trace);
    }
    return touched;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("Bullet: skipping far pairs' narrow phase changes no bit of a part of several boxes seating and leaving") {
    const SceneFile rail = shipped("rail-3d");
    std::vector<double> traces[2];
    bullet::PairCounts counts[2];
    for (const bool cull : {false, true}) {
        bullet::BulletScene scene = bullet::scene_from(rail);
        scene.contact.cull_far_pairs = cull;
        const bullet::BulletEngine engine(scene);
        bullet::BulletWorld world = engine.make_world(1);
        world.set_enabled(0, true);
        world.reset_body(0, rail.task.start, Twist::Zero());
        CHECK(pull(world, engine, rail.task.goal.goal, 1500, traces[cull]));
        (void)pull(world, engine, rail.task.start, 1500, traces[cull]);
        counts[cull] = world.pair_counts();
    }
    CHECK(same_bits(traces[0], traces[1]));
    CHECK(counts[0].culled == 0);
    CHECK(counts[1].pairs == counts[0].pairs);
    // Far from the rail at the start and the end, on it between.
    CHECK(counts[1].culled > counts[1].pairs / 10);
    CHECK(counts[1].culled < counts[1].pairs);
}

TEST_CASE("Puzzle-3D on Bullet: a part of several boxes grows the same B-EST tree with 1 and with 2 threads") {
    const SceneFile file = shipped("puzzle-3d");
    std::vector<ParticleBelief> beliefs[2];
    for (const std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
        AssemblyTask task = file.task;
        task.planner.threads = threads;
        const auto dynamics = make_planning_dynamics(bullet::BulletEngine(bullet::scene_from(file)), task);
        auto planner = make_best(dynamics, task, task.start_belief(10, 1), 1);
        Termination stop = Termination::after_iterations(600);
        (void)planner.plan(stop);
        for (const auto& node : planner.tree().nodes()) beliefs[threads - 1].push_back(node.belief);
    }
    REQUIRE(beliefs[0].size() == beliefs[1].size());
    REQUIRE(beliefs[0].size() > 100);
    for (std::size_t i = 0; i < beliefs[0].size(); ++i) {
        CAPTURE(i);
        CHECK(bitwise_equal(beliefs[0][i], beliefs[1][i]));
    }
}
