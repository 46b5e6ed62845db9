// Mesh files in scenes: Peg-3D built from OBJ pieces behaves as the box scene;
// STL parts and fixtures, concave ones cut into pieces, behave as drawn.
#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"
#include "support/lowered_peg.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace aobest;

namespace {

SceneFile shipped(const std::string& name) { return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json"); }

// Lowered as the other peg-in-hole tests lower it (support/lowered_peg.hpp).
Particle lowered(const SceneFile& file, double x) {
    return test::lowered(bullet::scene_from(file), file.task, x);
}

}  // namespace

TEST_CASE("peg-3d-mesh.json reads the peg and the concave block as convex pieces") {
    const SceneFile mesh = shipped("peg-3d-mesh");
    const bullet::BulletScene scene = bullet::scene_from(mesh);
    REQUIRE(scene.object_pieces.size() == 1);
    CHECK(scene.object_pieces[0].vertices.size() == 8);
    CHECK(scene.object.empty());
    CHECK(scene.environment_pieces.size() == 5);
    // The millimetre file is scaled to metres: the peg spans 50 mm.
    double top = -1.0;
    for (const Vector3& v : scene.object_pieces[0].vertices) top = std::max(top, v.z());
    CHECK(top == doctest::Approx(0.025));
    // Same bounding extents as the box scene, so the same driven inertia.
    const bullet::BulletScene boxes = bullet::scene_from(shipped("peg-3d"));
    CHECK(scene.inertia.principal_inertia_kgm2.isApprox(boxes.inertia.principal_inertia_kgm2, 1e-12));
}

TEST_CASE("the mesh peg rests on the top face and enters the hole as the box peg does") {
    const SceneFile mesh = shipped("peg-3d-mesh");
    const SceneFile boxes = shipped("peg-3d");
    // Beside the hole: the peg stops on the top face (centre 25 mm up). The
    // hull is shrunk by the margin, so the surfaces agree to a tenth of a mm.
    const Particle on_mesh = lowered(mesh, 0.02);
    const Particle on_boxes = lowered(boxes, 0.02);
    REQUIRE(on_mesh.alive);
    REQUIRE(on_boxes.alive);
    CHECK(on_boxes.pose.position.z() == doctest::Approx(0.025).epsilon(0.004));
    CHECK(std::abs(on_mesh.pose.position.z() - on_boxes.pose.position.z()) < 1e-4);
    // Over the hole: both pegs go in and reach the goal, 25 mm deep.
    const ParticleGoalBall goal(mesh.task.goal);
    CHECK(goal.reached(lowered(mesh, 0.0)));
    CHECK(goal.reached(lowered(boxes, 0.0)));
}

TEST_CASE("the L part's notch stays empty: a post in it touches nothing, the same post in an arm overlaps") {
    bullet::BulletScene scene = bullet::scene_from(shipped("l-pocket-3d"));
    REQUIRE(scene.object_pieces.size() == 2);
    // The notch's middle, in the part frame (the L's centroid is 5/3 mm off its corner).
    const Vector3 notch(0.005 + 0.005 / 3.0, 0.005 + 0.005 / 3.0, 0.0);
    scene.environment = {{Pose{notch, Eigen::Quaterniond::Identity()}, Vector3(0.002, 0.002, 0.01)}};
    scene.environment_pieces.clear();
    const bullet::BulletEngine engine(scene);
    auto world = engine.make_world(1);
    world.set_enabled(0, true);
    world.reset_body(0, Pose{}, Twist::Zero());
    CHECK(world.penetration_depth(0) == 0.0);
    world.reset_body(0, Pose{Vector3(0.01, 0.0, 0.0), Eigen::Quaterniond::Identity()}, Twist::Zero());
    CHECK(world.penetration_depth(0) > 1e-5);
}

TEST_CASE("the round STL peg enters the round STL hole and reaches the goal; beside it, it rests on the top face") {
    const SceneFile round = shipped("round-peg-3d");
    const bullet::BulletScene scene = bullet::scene_from(round);
    CHECK(scene.object_pieces.size() == 1);
    CHECK(scene.environment_pieces.size() > 4);
    const ParticleGoalBall goal(round.task.goal);
    CHECK(goal.reached(lowered(round, 0.0)));
    const Particle beside = lowered(round, 0.02);
    REQUIRE(beside.alive);
    CHECK(beside.pose.position.z() == doctest::Approx(0.025).epsilon(0.004));
}

TEST_CASE("with contact.bullet.environment_mesh \"triangles\" the block is triangle meshes, and the peg still rests and enters") {
    SceneFile file = shipped("peg-3d-mesh");
    file.contact.sections["bullet"] = json::parse(R"({"margin_m": 0.0001, "environment_mesh": "triangles"})");
    const bullet::BulletScene scene = bullet::scene_from(file);
    CHECK(scene.environment_meshes.size() == 5);
    CHECK(scene.environment_pieces.empty());
    const ParticleGoalBall goal(file.task.goal);
    CHECK(goal.reached(lowered(file, 0.0)));
    const Particle beside = lowered(file, 0.02);
    REQUIRE(beside.alive);
    CHECK(beside.pose.position.z() == doctest::Approx(0.025).epsilon(0.004));
}

TEST_CASE("a mesh piece thinner than the collision margin is refused with the member and the file") {
    SceneFile file = shipped("peg-3d-mesh");
    file.contact.sections["bullet"] = json::parse(R"({"margin_m": 0.009})");
    const std::string expected = "part.meshes[0].path: value \"" + file.part_meshes[0].path +
                                 "\" convex piece 1 of 1 is thinner than twice the collision margin";
    CHECK_THROWS_WITH_AS((void)bullet::scene_from(file), doctest::Contains(expected.c_str()), InvalidInput);
}
