#include "aobest/backends/analytic/from_scene_file.hpp"
#include "aobest/io/scene_file.hpp"
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <limits>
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
    const auto from_file = make_planning_dynamics(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task);
    const auto toy = analytic::toy_peg();
    const auto built_in = make_planning_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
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
          "aobest: planner.belief_sampling: value \"lhs\" must be \"independent\", \"stratified\" or \"polar\" (bad.json:7)");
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
                         doctest::Contains("part.meshes[0].path: value '"), InvalidInput);
    CHECK_THROWS_WITH_AS((void)analytic::scene_from(load_scene_file(shipped("peg-3d-mesh"))),
                         doctest::Contains("the analytic backend takes boxes only"), InvalidInput);
}

TEST_CASE("a backend's restriction, given to the reader, is refused by its rule before the goal's overlap") {
    // The minimal scene's floor turned about x: a rotated box, whose top
    // face rises to the part at the goal, 50 mm aside in y.
    std::string text = minimal;
    text.replace(text.find(R"("position_m": [0, 0, -0.1])"), 26,
                 R"("position_m": [0, 0, -0.1], "rotation_rad": [0.5, 0, 0])");
    text.replace(text.find(R"("start")"), 7, R"("goal": {"position_m": [0, 0.05, -0.05]}, "start")");
    const json::Value doc = json::parse(text, "turned.json");
    CHECK_THROWS_WITH_AS((void)read_scene(doc, "turned.json"), doctest::Contains("goal.position_m: value "),
                         InvalidInput);
    CHECK_THROWS_WITH_AS((void)read_scene(doc, "turned.json", analytic::require_supported),
                         "aobest: environment.boxes[0].rotation_rad: value [0.5, 0, 0] cannot be used: the analytic "
                         "backend takes axis-aligned boxes only, rotation_rad [0, 0, 0] (turned.json:4)",
                         InvalidInput);
}

TEST_CASE("contact_spread gives each particle its own contact parameters, drawn within the bounds given") {
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact_spread\": {\"friction\": [0.2, 0.5], \"stiffness_N_per_m\": [1e4, 1e6], "
                                 "\"damping_Ns_per_m\": [50, 100]}\n");
    const SceneFile file = read_scene(json::parse(text, "spread.json"), "spread.json");
    REQUIRE(file.task.contact_spread.friction);
    CHECK(file.task.contact_spread.friction->min == 0.2);
    CHECK(file.task.contact_spread.friction->max == 0.5);
    CHECK(file.task.contact_spread.stiffness_N_per_m->max == 1e6);
    const ParticleBelief b = file.task.start_belief(6, 1);
    for (std::size_t i = 0; i < 6; ++i) {
        const ContactMaterial& m = b.traits_of(i).material;
        REQUIRE(m.friction);
        CHECK(*m.friction >= 0.2);
        CHECK(*m.friction <= 0.5);
    }
    // The evaluation's fresh grasps come from the same distribution.
    CHECK(file.task.start_distribution().contact.friction->max == 0.5);
    // Without the member, every particle has the scene's contact.
    const SceneFile plain = read_scene(json::parse(minimal, "plain.json"), "plain.json");
    CHECK(plain.task.contact_spread.empty());
    CHECK(plain.task.start_belief(3, 1).traits_of(2).material.nominal());
}

TEST_CASE("contact_spread's errors name the field, the file and line") {
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact_spread\": {\"friction\": [0.5, 0.2]}\n");
    CHECK(refusal(text) == "aobest: contact_spread.friction.max: value 0.2 must be >= contact_spread.friction.min = "
                           "0.5 (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact_spread\": {\"friction\": 0.3}\n");
    CHECK(refusal(text) ==
          "aobest: contact_spread.friction: value 0.3 must be an array [min, max] of 2 numbers (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact_spread\": {\"stiffness_N_per_m\": [1e4, 1e5]}\n");
    CHECK(refusal(text).find("contact_spread.damping_Ns_per_m: value missing") != std::string::npos);
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact_spread\": {\"frction\": [0.1, 0.2]}\n");
    CHECK(refusal(text).find("contact_spread.frction: value") != std::string::npos);
}

TEST_CASE("planning margins: the planner's problem is stricter, the judged one unchanged") {
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"wrench_fraction\": 0.8, \"noise_scale\": 2, "
                                 "\"goal_radius_fraction\": 0.5},\n  \"goal\": {\"radius_m\": 0.002}\n");
    const SceneFile file = read_scene(json::parse(text, "margins.json"), "margins.json");
    const AssemblyTask& task = file.task;
    CHECK(task.planning_assembly().limits.max_force_N == doctest::Approx(0.8 * task.assembly.limits.max_force_N));
    CHECK(task.planning_assembly().limits.max_torque_Nm == doctest::Approx(0.8 * task.assembly.limits.max_torque_Nm));
    CHECK(task.planning_goal().radius_m == doctest::Approx(0.001));
    CHECK(task.goal.radius_m == 0.002);
    // The same draws, twice as far out; the judged distribution keeps the file's noise.
    AssemblyTask unscaled = task;
    unscaled.margins.noise_scale = 1.0;
    const ParticleBelief wide = task.start_belief(5, 4);
    const ParticleBelief plain = unscaled.start_belief(5, 4);
    for (std::size_t i = 0; i < 5; ++i)
        CHECK(wide.grasp_error(i).position.x() == doctest::Approx(2.0 * plain.grasp_error(i).position.x()));
    CHECK(task.start_distribution().noise.translation_sigma_m == unscaled.noise.translation_sigma_m);
    // The defaults are the paper's problem.
    const AssemblyTask paper = read_scene(json::parse(minimal, "plain.json"), "plain.json").task;
    CHECK(paper.planning_assembly().limits.max_force_N == paper.assembly.limits.max_force_N);
    CHECK(paper.planning_goal().radius_m == paper.goal.radius_m);
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"wrench_fraction\": 1.5}\n");
    CHECK(refusal(text) == "aobest: planner.wrench_fraction: value 1.5 must lie in (0, 1] (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"noise_scale\": 0}\n");
    CHECK(refusal(text).find("planner.noise_scale: value 0 must be > 0") != std::string::npos);
}

TEST_CASE("planner.time_rate_W reaches the cost of the dynamics made from the task") {
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"planner\": {\"time_rate_W\": 0.5}\n");
    const SceneFile file = read_scene(json::parse(text, "rate.json"), "rate.json");
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task);
    CHECK(dynamics.cost().time_rate() == 0.5);
    CHECK(make_planning_dynamics(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task).cost().time_rate() ==
          0.5);
    // Holding still in free space costs the time floor alone: 0.5 J/s for 0.1 s.
    auto ws = dynamics.make_workspace();
    ParticleBelief next;
    const SegmentOutcome o = dynamics.propagate(file.task.start_belief(2, 1), hold(0.1), next, ws);
    CHECK(o.cost == doctest::Approx(0.05));
}

TEST_CASE("a time step that would make a segment take more than a million steps is refused by its field") {
    std::string text = minimal;
    text.insert(1, "\n  \"time_step_s\": 1e-9,");
    const std::string message = refusal(text);
    CAPTURE(message);
    CHECK(message.find("time_step_s: value 1e-09 makes a segment of") != std::string::npos);
    CHECK(message.find("take more than 1e+06 steps") != std::string::npos);
    CHECK(message.find("bad.json:2") != std::string::npos);
}

TEST_CASE("contact keeps each backend's section as written, for the backend to read") {
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact\": {\"friction\": 0.4,\n    \"engine\": {\"gain\": 2,\n      \"mode\": \"x\"}}\n");
    const SceneFile file = read_scene(json::parse(text, "sections.json"), "sections.json");
    CHECK(file.contact.friction == 0.4);
    REQUIRE(file.contact.sections.count("engine") == 1);
    CHECK(file.contact.sections.at("engine").find("gain") != nullptr);
    // Every member's line is recorded, so a backend's later error is placed.
    CHECK(file.located(InvalidInput("contact.engine.mode", "bad")).message() == "bad (sections.json:9)");
    // The backend's reader refuses what it does not take, with file and line.
    double gain = 0.0;
    try {
        read_contact_section(file, "engine", [&](detail::ObjectReader& section) { section.number("gain", gain); });
        FAIL("no error");
    } catch (const InvalidInput& e) {
        CHECK(std::string(e.what()) == "aobest: contact.engine.mode: value \"x\" is not a field of this object (sections.json:9)");
    }
    CHECK(gain == 2.0);
    // A section the file does not have reads as empty.
    read_contact_section(file, "other", [](detail::ObjectReader& section) { CHECK(section.keys().empty()); });
}

TEST_CASE("contact refuses a member that moved to a backend's section, naming where, and a non-object") {
    std::string text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact\": {\"margin_m\": 0.0001}\n");
    CHECK(refusal(text) == "aobest: contact.margin_m: value 1e-04 has moved to contact.bullet.margin_m (bad.json:7)");
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact\": {\"transition_speed_mps\": 0.005}\n");
    CHECK(refusal(text).find("has moved to contact.simbody.transition_speed_mps") != std::string::npos);
    text = minimal;
    text.insert(text.rfind('}'), ",\n  \"contact\": {\"frction\": 0.3}\n");
    CHECK(refusal(text).find("aobest: contact.frction: value 0.3 is not a field of this object") != std::string::npos);
}

TEST_CASE("a member the file leaves out has the C++ default: the reader starts from the structs") {
    std::string text = minimal;
    text.erase(text.find("  \"dof\": \"3d\",\n"), std::string("  \"dof\": \"3d\",\n").size());
    const SceneFile file = read_scene(json::parse(text, "defaults.json"), "defaults.json");
    const SceneFile scene_defaults;
    const AssemblyTask task_defaults;
    const AssemblyTask& task = file.task;
    CHECK(task.dof == task_defaults.dof);
    CHECK(task.cell_position_m == task_defaults.cell_position_m);
    CHECK(task.cell_rotation_rad == task_defaults.cell_rotation_rad);
    CHECK(task.cell_size() == task_defaults.cell_size());
    CHECK(task.planner.spread_cell == task_defaults.planner.spread_cell);
    CHECK(task.sampler.max_linear_speed_mps == task_defaults.sampler.max_linear_speed_mps);
    CHECK(task.sampler.max_duration_s == task_defaults.sampler.max_duration_s);
    CHECK(task.sampler.steer_rotation_length_m == task_defaults.sampler.steer_rotation_length_m);
    CHECK(task.goal.radius_m == task_defaults.goal.radius_m);
    CHECK(task.goal.approach_radius_m == task_defaults.goal.approach_radius_m);
    CHECK(task.noise.translation_sigma_m == task_defaults.noise.translation_sigma_m);
    CHECK(task.assembly.impedance.translational_stiffness_N_per_m ==
          task_defaults.assembly.impedance.translational_stiffness_N_per_m);
    CHECK(task.assembly.limits.max_force_N == task_defaults.assembly.limits.max_force_N);
    CHECK(task.assembly.bounds.max_rotation_rad == task_defaults.assembly.bounds.max_rotation_rad);
    CHECK(task.planner.goal_bias == task_defaults.planner.goal_bias);
    CHECK(task.planner.guide_nodes == task_defaults.planner.guide_nodes);
    CHECK(task.belief_sampling == task_defaults.belief_sampling);
    CHECK(task.time_rate_W == task_defaults.time_rate_W);
    CHECK(task.margins.wrench_fraction == task_defaults.margins.wrench_fraction);
    CHECK(file.time_step_s == scene_defaults.time_step_s);
    CHECK(file.plan_time_step_s == file.time_step_s);  // documented: default equal to time_step_s
    CHECK(file.particles == scene_defaults.particles);
    CHECK(file.time_budget_s == scene_defaults.time_budget_s);
    CHECK(file.part_mass_kg == scene_defaults.part_mass_kg);
    CHECK(file.apparent_inertia.mass_kg == scene_defaults.apparent_inertia.mass_kg);
    CHECK(file.contact.friction == scene_defaults.contact.friction);
}

TEST_CASE("the DoF is the task's alone: the cells follow it") {
    AssemblyTask task;
    task.dof = DofProjection::spatial5;
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(task.cell_size() == Vector6(task.cell_position_m, task.cell_position_m, task.cell_position_m,
                                      task.cell_rotation_rad, task.cell_rotation_rad, inf));
    task.dof = DofProjection::planar3;
    CHECK(task.cell_size() == Vector6(task.cell_position_m, inf, task.cell_position_m, inf, task.cell_rotation_rad, inf));
}
