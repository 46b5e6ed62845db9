// Every scene-file field reaches the model: Peg-3D on the analytic backend,
// built as the tools build it (the judged dynamics from the file, B-EST over
// the planning dynamics from `planning_scene()`, the start belief of
// `planner.particles` grasps). The backend-only fields have their rows in
// the backend test programs (tests/backends/*/scene_fields.cpp).

#include "aobest/assembly/assembly_planner.hpp"
#include "aobest/backends/analytic/from_scene_file.hpp"
#include "support/scene_fields.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace aobest;
using namespace aobest::test;

namespace {

using Dynamics = AssemblyDynamics<analytic::PlanarBoxEngine>;

struct Model {
    SceneFile file;
    Dynamics judged;  ///< what rollouts and checks run on
    AssemblyBest<PlanningDynamics<analytic::PlanarBoxEngine>> planner;
};

Model build(const SceneFile& file) {
    Dynamics judged = make_dynamics(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task);
    const auto planning =
        make_planning_dynamics(analytic::PlanarBoxEngine(analytic::scene_from(file.planning_scene())), file.task);
    return {file, judged, make_best(planning, file.task, file.task.start_belief(file.particles, 7), 7)};
}

const ParticleBelief& start(const Model& m) { return m.planner.start(); }

// Sum over the planning grasps of |a coordinate of the grasp error|: linear
// in the noise the grasps are drawn with.
double grasp_spread(const Model& m, int axis) {
    double sum = 0.0;
    for (std::size_t i = 0; i < start(m).particle_count(); ++i) {
        const Pose& e = start(m).grasp_error(i);
        sum += std::abs(axis < 3 ? e.position[axis] : rotation_log(e.orientation)[axis - 3]);
    }
    return sum;
}

// 1 when every particle carries a contact parameter inside [lo, hi].
template <class Member>
double every_material_within(const Model& m, Member member, double lo, double hi) {
    for (std::size_t i = 0; i < start(m).particle_count(); ++i) {
        const auto& value = start(m).traits_of(i).material.*member;
        if (!value || *value < lo || *value > hi) return 0.0;
    }
    return 1.0;
}

const AssemblyParams& judged(const Model& m) { return m.judged.params(); }
const AssemblyParams& planned(const Model& m) { return m.planner.dynamics().params(); }
const BestParams& best(const Model& m) { return m.planner.params(); }
const PiecewiseLinearVelocityParams& sampler(const Model& m) { return m.planner.sampler().params(); }
const GoalBallParams& goal(const Model& m) { return m.planner.goal().params(); }

// The part: 10 x 50 mm, 0.1 kg; its solid-box inertia about y.
constexpr double part_inertia_y = 0.1 / 12.0 * (0.01 * 0.01 + 0.05 * 0.05);

const std::vector<FieldRow<Model>> rows{
    {"name", R"("renamed")", [](const Model& m) { return m.file.task.name == "renamed" ? 1.0 : 0.0; }, becomes(1.0)},
    {"time_step_s", "0.0005", [](const Model& m) { return m.judged.engine().time_step(); }, becomes(0.0005)},
    {"part.mass_kg", "0.3", [](const Model& m) { return m.judged.engine().body_inertia().mass_kg; }, becomes(1.3)},
    {"part.boxes", R"([{"half_extents": [0.004, 0.005, 0.025]}])",
     [](const Model& m) { return m.judged.engine().scene().object_half_extents.x(); }, becomes(0.004)},
    {"apparent_inertia.mass_kg", "2", [](const Model& m) { return m.judged.engine().body_inertia().mass_kg; },
     becomes(2.1)},
    {"apparent_inertia.inertia_kgm2", "0.02",
     [](const Model& m) { return m.judged.engine().body_inertia().principal_inertia_kgm2.y(); },
     becomes(0.02 + part_inertia_y)},
    {"environment.boxes", R"([{"half_extents": [0.1, 0.1, 0.01], "position_m": [0, 0, -0.1]}])",
     [](const Model& m) { return static_cast<double>(m.judged.engine().scene().obstacles.size()); }, becomes(1.0)},
    {"start.position_m", "[0.002, 0, 0.04]", [](const Model& m) { return start(m).set_point.pose.position.x(); },
     becomes(0.002)},
    {"start.rotation_rad", "[0, 0.01, 0]",
     [](const Model& m) { return rotation_log(start(m).set_point.pose.orientation).y(); }, becomes(0.01)},
    // The goal moves within the hole's clearance: a goal in its wall or floor is refused.
    {"goal.position_m", "[0, 0, 0.001]", [](const Model& m) { return goal(m).goal.position.z(); }, becomes(0.001)},
    {"goal.rotation_rad", "[0, 0.001, 0]", [](const Model& m) { return rotation_log(goal(m).goal.orientation).y(); },
     becomes(0.001)},
    {"goal.radius_m", "0.002", [](const Model& m) { return goal(m).radius_m; }, becomes(0.002)},
    {"goal.rotation_length_m", "0.03", [](const Model& m) { return goal(m).rotation_length_m; }, becomes(0.03)},
    {"goal.fraction", "0.8", [](const Model& m) { return goal(m).fraction; }, becomes(0.8)},
    {"goal.rest_speed_mps", "0.01", [](const Model& m) { return goal(m).rest_speed_mps; }, becomes(0.01)},
    {"goal.rest_angular_speed_radps", "0.1", [](const Model& m) { return goal(m).rest_angular_speed_radps; },
     becomes(0.1)},
    {"goal.approach_radius_m", "0.008", [](const Model& m) { return goal(m).approach_radius_m; }, becomes(0.008)},
    {"goal.steer_press_m", "0.003", [](const Model& m) { return goal(m).steer_press_m; }, becomes(0.003)},
    {"goal.steer_press_rad", "0.04", [](const Model& m) { return goal(m).steer_press_rad; }, becomes(0.04)},
    {"noise.translation_sigma_m", "0.005", [](const Model& m) { return grasp_spread(m, 0); }, scales_by(2.0)},
    {"noise.rotation_sigma_rad", "0.03", [](const Model& m) { return grasp_spread(m, 4); }, scales_by(2.0)},
    {"contact_spread.friction", "[0.1, 0.2]",
     [](const Model& m) { return every_material_within(m, &ContactMaterial::friction, 0.1, 0.2); }, becomes(1.0)},
    {"contact_spread.stiffness_N_per_m", "[1e5, 1e6]",
     [](const Model& m) { return every_material_within(m, &ContactMaterial::stiffness_N_per_m, 1e5, 1e6); },
     becomes(1.0),
     {{"contact_spread.damping_Ns_per_m", "[50, 500]"}}},
    {"contact_spread.damping_Ns_per_m", "[50, 500]",
     [](const Model& m) { return every_material_within(m, &ContactMaterial::damping_Ns_per_m, 50, 500); },
     becomes(1.0),
     {{"contact_spread.stiffness_N_per_m", "[1e5, 1e6]"}}},
    {"impedance.translational_stiffness_N_per_m", "800",
     [](const Model& m) { return judged(m).impedance.translational_stiffness_N_per_m; }, becomes(800.0)},
    {"impedance.rotational_stiffness_Nm_per_rad", "40",
     [](const Model& m) { return judged(m).impedance.rotational_stiffness_Nm_per_rad; }, becomes(40.0)},
    {"impedance.damping_ratio", "0.7", [](const Model& m) { return judged(m).impedance.damping_ratio; },
     becomes(0.7)},
    {"limits.max_force_N", "25", [](const Model& m) { return judged(m).limits.max_force_N; }, becomes(25.0)},
    {"limits.max_torque_Nm", "2", [](const Model& m) { return judged(m).limits.max_torque_Nm; }, becomes(2.0)},
    {"bounds.min_position_m", "[-0.02, 0, -0.03]", [](const Model& m) { return judged(m).bounds.min_position_m.x(); },
     becomes(-0.02)},
    {"bounds.max_position_m", "[0.02, 0, 0.06]", [](const Model& m) { return judged(m).bounds.max_position_m.x(); },
     becomes(0.02)},
    {"bounds.max_rotation_rad", "0.15", [](const Model& m) { return judged(m).bounds.max_rotation_rad; },
     becomes(0.15)},
    {"contact.friction", "0.5", [](const Model& m) { return m.judged.engine().scene().contact.friction; },
     becomes(0.5)},
    {"sampler.max_linear_speed_mps", "0.04", [](const Model& m) { return sampler(m).max_linear_speed_mps; },
     becomes(0.04)},
    {"sampler.max_angular_speed_radps", "0.2", [](const Model& m) { return sampler(m).max_angular_speed_radps; },
     becomes(0.2)},
    {"sampler.min_duration_s", "0.1", [](const Model& m) { return sampler(m).min_duration_s; }, becomes(0.1)},
    {"sampler.max_duration_s", "0.6", [](const Model& m) { return sampler(m).max_duration_s; }, becomes(0.6)},
    {"sampler.stop_probability", "0.3", [](const Model& m) { return sampler(m).stop_probability; }, becomes(0.3)},
    {"sampler.stop_duration_s", "0.1", [](const Model& m) { return sampler(m).stop_duration_s; }, becomes(0.1)},
    {"sampler.settle_duration_s", "0.4", [](const Model& m) { return sampler(m).settle_duration_s; }, becomes(0.4)},
    {"sampler.slide_probability", "0.3", [](const Model& m) { return sampler(m).slide_probability; }, becomes(0.3)},
    {"sampler.slide_press_m", "0.004", [](const Model& m) { return sampler(m).slide_press_m; }, becomes(0.004)},
    {"sampler.fine_probability", "0.3", [](const Model& m) { return sampler(m).fine_probability; }, becomes(0.3)},
    {"sampler.fine_scale", "0.5", [](const Model& m) { return sampler(m).fine_scale; }, becomes(0.5)},
    {"sampler.steer_rotation_length_m", "0.03", [](const Model& m) { return sampler(m).steer_rotation_length_m; },
     becomes(0.03)},
    {"cells.position_m", "0.004", [](const Model& m) { return m.planner.cells().cell_size()[0]; }, becomes(0.004)},
    {"cells.rotation_rad", "0.05", [](const Model& m) { return m.planner.cells().cell_size()[4]; }, becomes(0.05)},
    {"cells.spread_m", "0.002", [](const Model& m) { return best(m).spread_cell; }, becomes(0.002)},
    {"planner.particles", "7", [](const Model& m) { return static_cast<double>(start(m).particle_count()); },
     becomes(7.0)},
    // The tools' default budget (aobest-plan's --time); no model holds it.
    {"planner.time_budget_s", "20", [](const Model& m) { return m.file.time_budget_s; }, becomes(20.0)},
    {"planner.time_step_s", "0.002", [](const Model& m) { return m.planner.dynamics().engine().time_step(); },
     becomes(0.002)},
    {"planner.min_surviving_fraction", "0.9", [](const Model& m) { return best(m).min_surviving_fraction; },
     becomes(0.9)},
    {"planner.max_plan_duration_s", "20", [](const Model& m) { return best(m).max_plan_duration_s; }, becomes(20.0)},
    {"planner.cost_cells", "4", [](const Model& m) { return best(m).cost_cells; }, becomes(4.0)},
    {"planner.goal_bias", "0.3", [](const Model& m) { return best(m).goal_bias; }, becomes(0.3)},
    {"planner.goal_hold_s", "0.5", [](const Model& m) { return best(m).goal_hold_s; }, becomes(0.5)},
    {"planner.guide_nodes", "5", [](const Model& m) { return static_cast<double>(best(m).guide_nodes); },
     becomes(5.0)},
    {"planner.directed_share", "0.2", [](const Model& m) { return best(m).directed_share; }, becomes(0.2)},
    {"planner.goal_steer_share", "0.5", [](const Model& m) { return best(m).goal_steer_share; }, becomes(0.5)},
    {"planner.guard_force_N", "4", [](const Model& m) { return best(m).guard_force_N; }, becomes(4.0)},
    {"planner.belief_sampling", R"("independent")", [](const Model& m) { return grasp_spread(m, 0); }, {}},
    {"planner.time_rate_W", "0.05", [](const Model& m) { return m.judged.cost().time_rate(); }, becomes(0.05)},
    {"planner.wrench_fraction", "0.8", [](const Model& m) { return planned(m).limits.max_force_N; },
     scales_by(0.8)},
    {"planner.noise_scale", "1.5", [](const Model& m) { return grasp_spread(m, 0); }, scales_by(1.5)},
    {"planner.goal_radius_fraction", "0.5", [](const Model& m) { return goal(m).radius_m; }, scales_by(0.5)},
};

}  // namespace

TEST_CASE("every scene-file field reaches the model it sets (Peg-3D, analytic)") {
    check_rows(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json", rows, build);
}

TEST_CASE("the planning margins leave the judged model as the file has it") {
    const SceneFile file = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json");
    SceneFile margins = file;
    margins.task.margins.wrench_fraction = 0.8;
    margins.task.margins.goal_radius_fraction = 0.5;
    const Model m = build(margins);
    CHECK(judged(m).limits.max_force_N == file.task.assembly.limits.max_force_N);
    CHECK(planned(m).limits.max_force_N == doctest::Approx(0.8 * file.task.assembly.limits.max_force_N));
    CHECK(goal(m).radius_m == doctest::Approx(0.5 * file.task.goal.radius_m));
}

TEST_CASE("every documented scene-file field has a row, here or in a backend's test") {
    const std::set<std::string> documented = documented_fields(std::string(AOBEST_DOCS_DIR) + "/scene-files.md");
    std::set<std::string> covered = members_of(rows);
    // Read by one backend only; their rows are in that backend's tests.
    for (const char* member : {"dof", "part.meshes", "environment.meshes"}) covered.insert(member);
    for (const std::string& field : documented) {
        CAPTURE(field);
        // A backend's own section, contact.<backend>.<member>: its rows are
        // in that backend's test, which checks them against these docs.
        if (is_backend_setting(field)) continue;
        CHECK(covered.count(field) == 1);
    }
    for (const std::string& field : members_of(rows)) {
        CAPTURE(field);
        CHECK(documented.count(field) == 1);
    }
    CHECK(documented.size() >= 55);
}
