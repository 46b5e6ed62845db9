#include "aobest/backends/analytic/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace aobest;
using namespace aobest::test;

namespace {

std::string shipped(const std::string& name) { return std::string(AOBEST_SCENE_DIR) + "/" + name + ".json"; }

// The message of the InvalidInput that reading `text` raises.
std::string refusal(const std::string& text) {
    try {
        (void)read_scene(json::parse(text, "bad.json"), "bad.json");
    } catch (const InvalidInput& e) {
        return e.what();
    }
    return "no error";
}

const std::string minimal = R"({
  "dof": "3d",
  "part": {"boxes": [{"half_extents": [0.005, 0.005, 0.025]}]},
  "environment": {"boxes": [{"half_extents": [0.1, 0.1, 0.01], "position_m": [0, 0, -0.1]}]},
  "start": {"position_m": [0, 0, 0.04]}
})";

}  // namespace

TEST_CASE("the shipped scene files load") {
    for (const char* name : {"toy-peg", "peg-3d", "peg-5d"}) {
        CAPTURE(name);
        const SceneFile scene = load_scene_file(shipped(name));
        CHECK(scene.task.name == name);
        CHECK(scene.particles == 10);
        CHECK(scene.part.size() == 1);
        CHECK(scene.environment.size() >= 3);
    }
    const SceneFile mesh = load_scene_file(shipped("peg-3d-mesh"));
    REQUIRE(mesh.part_meshes.size() == 1);
    CHECK(mesh.part_meshes[0].scale == 0.001);
    CHECK(mesh.part_meshes[0].field == "part.meshes[0]");
    // Relative paths are resolved against the scene file's directory.
    CHECK(mesh.part_meshes[0].path == std::string(AOBEST_SCENE_DIR) + "/meshes/peg.obj");
    CHECK(mesh.environment_meshes.size() == 1);
    CHECK(load_scene_file(shipped("peg-5d")).task.dof == DofProjection::spatial5);
}

TEST_CASE("the wide Peg scenes are the strict ones with a 20 mm peg in a 21 mm hole, nothing else changed") {
    for (const char* dof : {"3d", "5d"}) {
        CAPTURE(dof);
        const SceneFile strict = load_scene_file(shipped(std::string("peg-") + dof));
        const SceneFile wide = load_scene_file(shipped(std::string("peg-") + dof + "-wide"));
        CHECK(wide.task.name == std::string("peg-") + dof + "-wide");
        CHECK(wide.part[0].half_extents.isApprox(Vector3(0.01, 0.01, 0.025)));
        CHECK(strict.part[0].half_extents.isApprox(Vector3(0.005, 0.005, 0.025)));
        // The hole: the inner faces of the x walls, and of the y walls in 5D.
        auto inner_face = [](const Box& wall, int axis) {
            return std::abs(wall.pose.position[axis]) - wall.half_extents[axis];
        };
        CHECK(inner_face(wide.environment[0], 0) == doctest::Approx(0.0105));
        CHECK(inner_face(wide.environment[2], 1) == doctest::Approx(0.0105));
        CHECK(inner_face(strict.environment[0], 0) == doctest::Approx(0.00525));
        CHECK(wide.task.goal.goal.position == strict.task.goal.goal.position);
        CHECK(wide.task.noise.translation_sigma_m == strict.task.noise.translation_sigma_m);
        CHECK(wide.part_mass_kg == strict.part_mass_kg);
        CHECK(wide.time_step_s == strict.time_step_s);
    }
}

TEST_CASE("planning may integrate at a coarser step than the scene's, a whole multiple of it") {
    CHECK(load_scene_file(shipped("peg-3d")).plan_time_step_s == 0.001);
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"time_step_s\": 0.002}\n");
    CHECK(refusal(text) == "no error");
    CHECK(read_scene(json::parse(text, "bad.json"), "bad.json").plan_time_step_s == 0.002);
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"time_step_s\": 0.0015}\n");
    CHECK(refusal(text) == "aobest: planner.time_step_s: value 0.0015 must be a whole multiple of time_step_s = "
                           "0.001, so that plans can be executed at it (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"time_step_s\": 0.0005}\n");
    CHECK(refusal(text).find("planner.time_step_s: value 5e-04 must be a whole multiple") != std::string::npos);
}

TEST_CASE("toy-peg.json is the built-in toy peg: the same seed plans the same bits") {
    const SceneFile file = load_scene_file(shipped("toy-peg"));
    const AnalyticDynamics from_file(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task.assembly);
    const auto toy = analytic::toy_peg();
    const AnalyticDynamics built_in(analytic::PlanarBoxEngine(toy.scene), toy.task.assembly);
    auto a = make_best(from_file, file.task, file.task.start_belief(4, 3), 3);
    auto b = make_best(built_in, toy.task, toy.task.start_belief(4, 3), 3);
    Termination sa = Termination::after_iterations(1500), sb = sa;
    (void)a.plan(sa);
    (void)b.plan(sb);
    REQUIRE(a.node_count() == b.node_count());
    for (std::size_t i = 0; i < a.node_count(); ++i) REQUIRE(bitwise_equal(a.tree()[i].belief, b.tree()[i].belief));
}

TEST_CASE("a scene file's errors name the field, the file and line, and the value") {
    CHECK(refusal(minimal) == "no error");
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"goal\": {\"fraction\": 1.5}\n");
    CHECK(refusal(text) == "aobest: goal.fraction: value 1.5 must lie in (0, 1] (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"nosie\": {}\n");
    CHECK(refusal(text) == "aobest: nosie: value an object is not a field of this object (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"noise\": {\"translation_sigma_m\": \"big\"}\n");
    CHECK(refusal(text) == "aobest: noise.translation_sigma_m: value \"big\" must be a number (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"limits\": {\"max_force_N\": -30}\n");
    CHECK(refusal(text) == "aobest: limits.max_force_N: value -30 must be > 0 (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"belief_sampling\": \"lhs\"}\n");
    CHECK(refusal(text) ==
          "aobest: planner.belief_sampling: value \"lhs\" must be \"independent\" or \"stratified\" (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"goal_bias\": 1}\n");
    CHECK(refusal(text).find("planner.goal_bias: value 1 must be < 1") != std::string::npos);
    CHECK(refusal(R"({"dof": "4d"})") == "aobest: dof: value \"4d\" must be one of \"3d\", \"5d\", \"6d\" (bad.json:1)");
    CHECK(refusal(R"({"dof": "3d", "part": {"boxes": []}})").find("part.boxes: value [] must hold at least one box") !=
          std::string::npos);
    try {
        (void)load_scene_file("/nonexistent/scene.json");
        FAIL("no error");
    } catch (const InvalidInput& e) {
        CHECK(e.field() == "scene_file");
    }
}

TEST_CASE("a malformed scene file is refused with its line") {
    try {
        (void)read_scene(json::parse("{\n\"dof\": \"3d\",,\n}", "broken.json"), "broken.json");
        FAIL("no error");
    } catch (const json::ParseError& e) {
        CHECK(std::string(e.what()) == "broken.json:2: expected a member name in double quotes");
    }
}

TEST_CASE("the analytic backend refuses a scene with meshes, naming the field") {
    CHECK_THROWS_WITH_AS((void)analytic::scene_from(load_scene_file(shipped("peg-3d-mesh"))),
                         doctest::Contains("part.meshes: value "), InvalidInput);
    CHECK_THROWS_WITH_AS((void)analytic::scene_from(load_scene_file(shipped("peg-3d-mesh"))),
                         doctest::Contains("the analytic backend takes boxes only"), InvalidInput);
}
