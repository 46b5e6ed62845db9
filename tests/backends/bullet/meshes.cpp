// Mesh files in scenes: Peg-3D built from OBJ pieces behaves as the box scene.
#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace aobest;

namespace {

using BulletDynamics = AssemblyDynamics<bullet::BulletEngine>;

SceneFile shipped(const std::string& name) { return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json"); }

// The nominal peg after the set point has moved down 40 mm at 20 mm/s from
// (x, 0, 40 mm) and held still for 0.5 s.
Particle lowered(const SceneFile& file, double x) {
    const BulletDynamics dynamics(bullet::BulletEngine(bullet::scene_from(file)), file.task.assembly);
    Pose start = file.task.start;
    start.position.x() = x;
    ParticleBelief belief = nominal_start_belief(start), next;
    auto ws = dynamics.make_workspace();
    Twist down = Twist::Zero();
    down[2] = -0.02;
    for (const SetPointRamp& u : {SetPointRamp{down, 0.1}, SetPointRamp{down, 1.9}, SetPointRamp{Twist::Zero(), 0.1},
                                  SetPointRamp{Twist::Zero(), 0.5}}) {
        dynamics.propagate(belief, u, next, ws);
        std::swap(belief, next);
    }
    return belief.particles[0];
}

std::string write_temp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path) << text;
    return path.string();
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

TEST_CASE("mesh files that cannot be used are refused with the field and the file") {
    const std::string missing = "/nonexistent/part.obj";
    try {
        (void)read_obj_pieces(missing, 0.001, Pose{}, "part.meshes[0]");
        FAIL("no error");
    } catch (const InvalidInput& e) {
        CHECK(e.field() == "part.meshes[0].path");
        CHECK(std::string(e.what()).find(missing) != std::string::npos);
    }
    const std::string flat = write_temp("aobest-flat.obj", "o sheet\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    bullet::BulletScene scene = bullet::scene_from(shipped("peg-3d"));
    scene.object_pieces = read_obj_pieces(flat, 0.01, Pose{}, "part.meshes[0]");
    CHECK_THROWS_WITH_AS(bullet::BulletEngine{scene}, doctest::Contains("are flat: a convex piece must span a volume"),
                         InvalidInput);
    const std::string triangle = write_temp("aobest-triangle.obj", "o tri\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    CHECK_THROWS_WITH_AS((void)read_obj_pieces(triangle, 1.0, Pose{}, "environment.meshes[1]"),
                         doctest::Contains("object \"tri\" has 3 vertices"), InvalidInput);
    CHECK_THROWS_WITH_AS((void)read_obj_pieces(triangle, 0.0, Pose{}, "environment.meshes[1]"),
                         doctest::Contains("environment.meshes[1].scale"), InvalidInput);
    std::filesystem::remove(flat);
    std::filesystem::remove(triangle);
}
