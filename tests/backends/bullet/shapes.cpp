// The Bullet backend's cheap shapes (backends/bullet/shapes.hpp): primitives
// fitted to convex pieces, simplified hulls, and triangle-mesh fixtures,
// each against the geometry it stands for.
#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"
#include "support/lowered_peg.hpp"
#include "peg_geometry.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

using namespace aobest;

namespace {

SceneFile shipped(const std::string& name) { return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json"); }

std::vector<Vector3> box_corners(const Pose& pose, const Vector3& half) {
    std::vector<Vector3> corners;
    for (int k = 0; k < 8; ++k)
        corners.push_back(pose.position + pose.orientation * Vector3(k & 1 ? half.x() : -half.x(),
                                                                     k & 2 ? half.y() : -half.y(),
                                                                     k & 4 ? half.z() : -half.z()));
    return corners;
}

// Peg-3D with its environment replaced by the block with the square hole as
// one triangle mesh (the same surfaces as the scene's five boxes).
bullet::BulletScene square_hole_mesh_scene(const SceneFile& boxes) {
    bullet::BulletScene scene = bullet::scene_from(boxes);
    bench::HoleBlock block;
    block.sides = 4;
    block.hole_radius_m = 0.00525 * std::sqrt(2.0);
    scene.environment.clear();
    scene.environment_meshes = {bench::hole_block_mesh(block)};
    return scene;
}

using test::lowered;

// A 10 x 10 x 50 mm peg pressed down with 5 N on a floor whose top is
// z = 0, its orientation held by a torque spring, pushed along x at 20 mm/s
// by a velocity-tracking force across the floor's cells (off their diagonal
// lines by 1.3 mm); the floor one box or `floor_mesh`. The height of its
// centre at each step.
std::vector<double> slide_across(const std::vector<TriangleMesh>& floor_mesh, bool correct_edges) {
    bullet::BulletScene scene;
    scene.object = {{Pose{}, Vector3(0.005, 0.005, 0.025)}};
    scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
    if (floor_mesh.empty())
        scene.environment = {{Pose{Vector3(0, 0, -0.005), Eigen::Quaterniond::Identity()}, Vector3(0.05, 0.05, 0.005)}};
    scene.environment_meshes = floor_mesh;
    scene.contact.correct_internal_edges = correct_edges;
    scene.dof = DofProjection::spatial6;
    const bullet::BulletEngine engine(scene);
    auto world = engine.make_world(1);
    world.set_enabled(0, true);
    world.reset_body(0, Pose{Vector3(-0.03, 0.0013, 0.025), Eigen::Quaterniond::Identity()}, Twist::Zero());
    std::vector<double> heights;
    for (int step = 0; step < 2500; ++step) {
        const Twist v = world.body_twist(0);
        Wrench w = Wrench::Zero();
        w[2] = -5.0;
        if (step >= 300) w[0] = 1000.0 * (0.02 - v[0]);  // slide once settled
        w.tail<3>() = -60.0 * world.body_pose(0).orientation.vec() - 0.5 * v.tail<3>();
        world.apply_wrench(0, w);
        world.step();
        heights.push_back(world.body_pose(0).position.z());
    }
    return heights;
}

// The largest height difference of two slides while sliding.
double largest_gap(const std::vector<double>& a, const std::vector<double>& b) {
    double gap = 0.0;
    for (std::size_t i = 300; i < a.size(); ++i) gap = std::max(gap, std::abs(a[i] - b[i]));
    return gap;
}

}  // namespace

TEST_CASE("a box's points are fitted by Bullet's box, a 32-gon prism's by its cylinder, near misses by neither") {
    const Pose placed{Vector3(0.01, -0.02, 0.003), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized()))};
    const Vector3 half(0.004, 0.006, 0.02);
    const auto box = bullet::fit_primitive(box_corners(placed, half), 5e-5);
    REQUIRE(box);
    CHECK(box->kind == bullet::PrimitiveFit::Kind::box);
    CHECK(box->deviation_m < 1e-12);
    // The fitted box has the same corners, whatever axes it chose.
    for (const Vector3& corner : box_corners(box->pose, box->half_extents)) {
        double nearest = 1.0;
        for (const Vector3& c : box_corners(placed, half)) nearest = std::min(nearest, (c - corner).norm());
        CHECK(nearest < 1e-12);
    }
    // Centred and aligned: exactly at the piece's frame, so no compound.
    const auto peg = bullet::fit_primitive(bench::prism_peg(4, 0.005 * std::sqrt(2.0), 0.025).vertices, 5e-5);
    REQUIRE(peg);
    CHECK(peg->kind == bullet::PrimitiveFit::Kind::box);
    CHECK(peg->pose.position == Vector3::Zero());
    CHECK(peg->pose.orientation.coeffs() == Eigen::Quaterniond::Identity().coeffs());
    CHECK(peg->half_extents.isApprox(Vector3(0.005, 0.005, 0.025), 1e-12));

    const auto round = bullet::fit_primitive(bench::prism_peg(32, 0.005, 0.025).vertices, 5e-5);
    REQUIRE(round);
    CHECK(round->kind == bullet::PrimitiveFit::Kind::cylinder);
    CHECK(round->half_extents.isApprox(Vector3(0.005, 0.005, 0.025), 1e-9));
    CHECK(round->pose.position == Vector3::Zero());
    // The polygon's sides fall short of the circle by r (1 - cos(pi / 32)).
    CHECK(round->deviation_m == doctest::Approx(0.005 * (1 - std::cos(std::numbers::pi / 32))).epsilon(1e-6));

    // Near misses: a corner moved by twice the tolerance, a 16-gon (sagitta
    // 0.096 mm), a 32-gon with one vertex 0.1 mm out.
    std::vector<Vector3> sheared = box_corners(placed, half);
    sheared[3] += 1e-4 * Vector3(1, 0, 0);
    CHECK_FALSE(bullet::fit_primitive(sheared, 5e-5));
    CHECK_FALSE(bullet::fit_primitive(bench::prism_peg(16, 0.005, 0.025).vertices, 5e-5));
    ConvexPiece bumped = bench::prism_peg(32, 0.005, 0.025);
    bumped.vertices[7].head<2>() *= 1.02;
    CHECK_FALSE(bullet::fit_primitive(bumped.vertices, 5e-5));
}

TEST_CASE("simplification drops the vertices that move the hull by less than the tolerance, and only those") {
    std::vector<Vector3> points = box_corners(Pose{}, Vector3(0.005, 0.005, 0.025));
    points.push_back(Vector3(0.0, 0.0, 0.025 + 2e-6));   // a face centre barely raised: may go
    points.push_back(Vector3(0.005 + 1e-6, 0.0, 0.01));  // likewise on a side
    points.push_back(Vector3(0.0, 0.0, -0.025 - 1e-3));  // a real tip: must stay
    const double tolerance = 1e-5;
    const std::vector<Vector3> kept = bullet::simplified_hull(points, tolerance);
    CHECK(kept.size() == 9);
    CHECK(std::find(kept.begin(), kept.end(), points.back()) != kept.end());
    // Every original point is within the tolerance of the smaller hull.
    const auto hull = bullet::internal::convex_hull(kept);
    REQUIRE(hull);
    for (const Vector3& p : points) {
        double outside = -1.0;
        for (int f = 0; f < hull->topology.faces.size(); ++f) {
            const std::vector<int> v = bullet::internal::face_vertices(*hull, f);
            const Vector3 a = bullet::internal::vertex(*hull, v[0]);
            const Vector3 n = (bullet::internal::vertex(*hull, v[1]) - a)
                                  .cross(bullet::internal::vertex(*hull, v[2]) - a)
                                  .normalized();
            outside = std::max(outside, n.dot(p - a));
        }
        CHECK(outside <= tolerance);
    }
    // A 32-gon peg has no vertex to spare at a tenth of its sagitta.
    CHECK(bullet::simplified_hull(bench::prism_peg(32, 0.005, 0.025).vertices, 2e-6).size() == 64);
}

TEST_CASE("a triangle mesh that is not a closed, outward surface is refused with the field") {
    bullet::BulletScene scene = bullet::scene_from(shipped("peg-3d"));
    bench::HoleBlock block;
    scene.environment_meshes = {bench::hole_block_mesh(block)};
    CHECK_NOTHROW(bullet::BulletEngine{scene});
    TriangleMesh open = scene.environment_meshes[0];
    open.triangles.pop_back();
    scene.environment_meshes = {open};
    CHECK_THROWS_WITH_AS(bullet::BulletEngine{scene},
                         doctest::Contains("scene.environment_meshes[0].triangles: value edge"), InvalidInput);
    TriangleMesh inside_out = bench::hole_block_mesh(block);
    for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
    scene.environment_meshes = {inside_out};
    CHECK_THROWS_WITH_AS(bullet::BulletEngine{scene}, doctest::Contains("must enclose a volume"), InvalidInput);
    TriangleMesh flat = bench::hole_block_mesh(block);
    flat.triangles[5] = {flat.triangles[5][0], flat.triangles[5][0], flat.triangles[5][1]};
    scene.environment_meshes = {flat};
    CHECK_THROWS_WITH_AS(bullet::BulletEngine{scene}, doctest::Contains("scene.environment_meshes[0].triangles[5]"),
                         InvalidInput);
    TriangleMesh far = bench::hole_block_mesh(block);
    far.triangles[2][1] = 100000;
    scene.environment_meshes = {far};
    CHECK_THROWS_WITH_AS(bullet::BulletEngine{scene}, doctest::Contains("100000"), InvalidInput);
    far = bench::hole_block_mesh(block);
    far.vertices[3].x() = std::nan("");
    scene.environment_meshes = {far};
    CHECK_THROWS_WITH_AS(bullet::BulletEngine{scene}, doctest::Contains("scene.environment_meshes[0].vertices[3]"),
                         InvalidInput);
}

TEST_CASE("a peg rests on a triangle-mesh block where it rests on the boxes, and slides into its hole") {
    const SceneFile boxes = shipped("peg-3d");
    const bullet::BulletScene mesh = square_hole_mesh_scene(boxes);
    const bullet::BulletScene box_scene = bullet::scene_from(boxes);
    const Particle on_mesh = lowered(mesh, boxes.task, 0.02);
    const Particle on_boxes = lowered(box_scene, boxes.task, 0.02);
    REQUIRE(on_mesh.alive);
    // The mesh's margin is 0, the peg's inside its box: the same surfaces.
    CHECK(std::abs(on_mesh.pose.position.z() - on_boxes.pose.position.z()) < 1e-4);
    const ParticleGoalBall goal(boxes.task.goal);
    CHECK(goal.reached(lowered(mesh, boxes.task, 0.0)));
    // The peg as a hull (primitives off) too.
    bullet::BulletScene hull_peg = mesh;
    hull_peg.object.clear();
    hull_peg.object_pieces = {bench::prism_peg(4, 0.005 * std::sqrt(2.0), 0.025)};
    hull_peg.contact.detect_primitives = false;
    CHECK(std::abs(lowered(hull_peg, boxes.task, 0.02).pose.position.z() - on_boxes.pose.position.z()) < 1e-4);
    CHECK(goal.reached(lowered(hull_peg, boxes.task, 0.0)));
}

TEST_CASE("a round peg goes into the round hole, as wedges and as one mesh") {
    const SceneFile boxes = shipped("peg-3d");
    bullet::BulletScene scene = bullet::scene_from(boxes);
    scene.object.clear();
    scene.object_pieces = {bench::prism_peg(32, 0.005, 0.025)};
    scene.environment.clear();
    const ParticleGoalBall goal(boxes.task.goal);
    for (const bool primitives : {true, false}) {
        CAPTURE(primitives);
        scene.contact.detect_primitives = primitives;
        scene.environment_meshes.clear();
        scene.environment_pieces = bench::hole_block_pieces(bench::HoleBlock{});
        CHECK(goal.reached(lowered(scene, boxes.task, 0.0)));
        scene.environment_pieces.clear();
        scene.environment_meshes = {bench::hole_block_mesh(bench::HoleBlock{})};
        CHECK(goal.reached(lowered(scene, boxes.task, 0.0)));
        // Beside the hole it rests on the top face (centre 25 mm up).
        CHECK(lowered(scene, boxes.task, 0.02).pose.position.z() == doctest::Approx(0.025).epsilon(0.004));
    }
}

TEST_CASE("internal edges of a meshed floor do not bump a sliding peg once corrected") {
    const std::vector<TriangleMesh> grid = {bench::gridded_slab(0.05, 0.01, 20)};  // 5 mm cells
    const std::vector<double> on_box = slide_across({}, true);
    const double corrected = largest_gap(slide_across(grid, true), on_box);
    const double raw = largest_gap(slide_across(grid, false), on_box);
    MESSAGE("height off the box floor's while sliding: corrected " << corrected << " m, uncorrected " << raw << " m");
    // Measured: 1.2 um corrected against 0.13 mm of bumps uncorrected.
    CHECK(corrected < 1e-5);
    CHECK(raw > 5e-5);
    CHECK(raw > 20.0 * corrected);
}

TEST_CASE("a body's result on a triangle mesh is the same alone and beside others") {
    const SceneFile boxes = shipped("peg-3d");
    for (const bool primitives : {true, false}) {
        CAPTURE(primitives);
        bullet::BulletScene scene = square_hole_mesh_scene(boxes);
        scene.object.clear();
        scene.object_pieces = {bench::prism_peg(4, 0.005 * std::sqrt(2.0), 0.025)};
        scene.contact.detect_primitives = primitives;
        const bullet::BulletEngine engine(scene);
        auto run = [&](std::size_t bodies) {
            auto world = engine.make_world(bodies);
            for (std::size_t k = 0; k < bodies; ++k) {
                world.set_enabled(k, true);
                world.reset_body(k, Pose{Vector3(0.001 * static_cast<double>(k), 0.0, 0.0255), Eigen::Quaterniond::Identity()},
                                 Twist::Zero());
            }
            for (int step = 0; step < 600; ++step) {
                for (std::size_t k = 0; k < bodies; ++k) {
                    Wrench w = Wrench::Zero();
                    w[0] = step < 300 ? 2.0 : -2.0;
                    w[2] = -3.0;
                    w[4] = 0.01;
                    world.apply_wrench(k, w);
                }
                world.step();
            }
            return std::make_pair(world.body_pose(0), world.body_twist(0));
        };
        const auto alone = run(1);
        const auto crowded = run(3);
        CHECK(std::memcmp(alone.first.position.data(), crowded.first.position.data(), 3 * sizeof(double)) == 0);
        CHECK(std::memcmp(alone.first.orientation.coeffs().data(), crowded.first.orientation.coeffs().data(),
                          4 * sizeof(double)) == 0);
        CHECK(std::memcmp(alone.second.data(), crowded.second.data(), 6 * sizeof(double)) == 0);
    }
}

TEST_CASE("an environment's mesh files enter as one triangle mesh each or as their pieces, as asked") {
    const bench::HoleBlock block;
    for (const auto how : {bullet::EnvironmentMesh::triangles, bullet::EnvironmentMesh::pieces}) {
        bullet::BulletScene scene = bullet::scene_from(shipped("peg-3d"));
        scene.environment.clear();
        bullet::add_environment_meshes(scene, how, {bench::hole_block_mesh(block)}, bench::hole_block_pieces(block));
        const bool triangles = how == bullet::EnvironmentMesh::triangles;
        CHECK(scene.environment_meshes.size() == (triangles ? 1u : 0u));
        CHECK(scene.environment_pieces.size() == (triangles ? 0u : 33u));
        CHECK_NOTHROW(bullet::BulletEngine{scene});
    }
}

TEST_CASE("a hull's bounding box is its points' grown by the margin, not by Bullet's default 4 cm") {
    // Bullet adds the margin once when it caches the box and once when asked
    // for it; its hull computer rounds by ~1e-5 of the extent.
    const double margin = 1e-4, slack = 2 * margin + 1e-5;
    const auto shape = bullet::internal::hull_shape(bench::prism_peg(32, 0.005, 0.025).vertices, margin);
    btVector3 lo, hi;
    shape->getAabb(btTransform::getIdentity(), lo, hi);
    CHECK(hi.x() <= 0.005 + slack);
    CHECK(hi.z() <= 0.025 + slack);
    CHECK(lo.z() >= -0.025 - slack);
    CHECK(hi.z() >= 0.025);
}

TEST_CASE("Peg-3D from its OBJ files, its pieces fitted as boxes, grows the box scene's B-EST tree bit for bit") {
    auto tree_costs = [](const SceneFile& file) {
        AssemblyTask task = file.task;
        task.assembly.threads = 1;
        task.planner.threads = 1;
        const auto dynamics = make_planning_dynamics(bullet::BulletEngine(bullet::scene_from(file)), task);
        auto planner = make_best(dynamics, task, task.start_belief(10, 5), 5);
        Termination stop = Termination::after_iterations(100);
        while (!stop.reached(planner.iterations()))
            if (planner.plan(stop).solved()) planner.restart();
        std::vector<double> costs;
        for (const auto& node : planner.tree().nodes()) costs.push_back(node.cost);
        return costs;
    };
    const std::vector<double> boxes = tree_costs(shipped("peg-3d"));
    const std::vector<double> meshes = tree_costs(shipped("peg-3d-mesh"));
    REQUIRE(boxes.size() == meshes.size());
    CHECK(boxes.size() > 50);
    CHECK(std::memcmp(boxes.data(), meshes.data(), boxes.size() * sizeof(double)) == 0);
}
