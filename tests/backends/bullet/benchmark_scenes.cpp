// The shipped Puzzle and Rail scenes have the geometry docs/benchmarks.md
// draws: the clearances, the lock under the plate, the zero-clearance slot,
// and starts free of the environment. Overlap is Bullet's own measure.
#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace aobest;

namespace {

SceneFile shipped(const std::string& name) { return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json"); }

/// The deepest overlap of the part with the environment when placed at the
/// goal pose moved by `shift` (m, world axes).
double overlap_at_goal(const SceneFile& file, const Vector3& shift) {
    const bullet::BulletEngine engine(bullet::scene_from(file));
    auto world = engine.make_world(1);
    world.set_enabled(0, true);
    Pose pose = file.task.goal.goal;
    pose.position += shift;
    world.reset_body(0, pose, Twist::Zero());
    return world.penetration_depth(0);
}

constexpr double touching = 1e-6;    // m: surfaces in contact, not overlapping
constexpr double overlapping = 5e-5; // m: half the least overlap of a shifted part (0.1 mm)

}  // namespace

TEST_CASE("Benchmark scenes: Puzzle-3D, Puzzle-5D and Rail-3D start free of the environment for any grasp drawn") {
    for (const std::string name : {"puzzle-3d", "puzzle-5d", "rail-3d"}) {
        CAPTURE(name);
        const SceneFile file = shipped(name);
        const AssemblyDynamics<bullet::BulletEngine> dynamics(bullet::BulletEngine(bullet::scene_from(file)),
                                                              file.task.assembly);
        for (std::uint64_t seed = 1; seed <= 20; ++seed) CHECK_NOTHROW(dynamics.check_start(file.task.start_belief(10, seed)));
    }
}

TEST_CASE("Benchmark scenes: the puzzle key fits its pocket with 1 mm to spare and is locked under the plate") {
    for (const std::string name : {"puzzle-3d", "puzzle-5d"}) {
        CAPTURE(name);
        const SceneFile file = shipped(name);
        CHECK(overlap_at_goal(file, Vector3::Zero()) <= touching);
        CHECK(overlap_at_goal(file, {0.0004, 0, 0}) <= touching);   // toe against the pocket's right wall at +0.5 mm
        CHECK(overlap_at_goal(file, {-0.0004, 0, 0}) <= touching);  // against its left wall at -0.5 mm
        CHECK(overlap_at_goal(file, {0.0006, 0, 0}) > overlapping);
        CHECK(overlap_at_goal(file, {-0.0006, 0, 0}) > overlapping);
        CHECK(overlap_at_goal(file, {0, 0, 0.005}) <= touching);    // lifted out of the pocket: still free
        CHECK(overlap_at_goal(file, {0, 0, 0.008}) > overlapping);         // further up, the toe meets the plate
    }
    const SceneFile five = shipped("puzzle-5d");
    CHECK(overlap_at_goal(five, {0, 0.0009, 0}) <= touching);  // walls in y, 1 mm a side
    CHECK(overlap_at_goal(five, {0, 0.0011, 0}) > overlapping);
    CHECK(overlap_at_goal(five, {0, -0.0011, 0}) > overlapping);
}

TEST_CASE("Benchmark scenes: Rail-3D seats the fuse on both lips with zero clearance") {
    const SceneFile file = shipped("rail-3d");
    CHECK(overlap_at_goal(file, Vector3::Zero()) <= touching);
    CHECK(overlap_at_goal(file, {0.0002, 0, 0}) > overlapping);   // the latch leg meets the -x lip
    CHECK(overlap_at_goal(file, {-0.0002, 0, 0}) > overlapping);  // the hook meets the +x lip
    CHECK(overlap_at_goal(file, {0, 0, -0.0002}) > overlapping);  // the back face rests on the lips
    CHECK(overlap_at_goal(file, {0, 0, 0.0005}) <= touching);
}
