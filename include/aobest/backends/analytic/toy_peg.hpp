#pragma once
// The toy peg: planar peg-in-hole on the analytic backend (`toy-peg`).
//
//   peg 10 mm x 50 mm, 0.1 kg      hole 10.5 mm wide, 25 mm deep
//                                  (0.25 mm a side: the paper's 5 % / 0.5 mm)
//   ┌──┐  start: peg bottom 15 mm above the surface, over the hole
//   │  │
//   └──┘
//  ████████    ████████  z = 0
//  ████████    ████████
//  ████████    ████████  z = -25 mm: goal, peg bottom on the hole's floor
//  ██████████████████
//
// Grasp noise σ = 2.5 mm and 0.015 rad is ten times the clearance per side,
// so a plan for the nominal grasp alone (standard EST) mostly lands the peg
// on the top face; robust plans find the hole through contact.

#include "aobest/assembly/assembly_task.hpp"
#include "aobest/assembly/impedance.hpp"
#include "aobest/backends/analytic/planar_box_engine.hpp"


namespace aobest::analytic {

struct ToyPeg {
    PlanarBoxScene scene;
    AssemblyTask task;
};

[[nodiscard]] inline ToyPeg toy_peg() {
    constexpr double peg_width = 0.010;
    constexpr double peg_length = 0.050;
    constexpr double hole_width = 0.0105;
    constexpr double hole_depth = 0.025;
    constexpr double block = 0.060;  // half-width of the whole fixture
    constexpr double floor_half = 0.005;
    constexpr double floor_centre_z = -0.030;  // -(hole_depth + floor_half), written so toy-peg.json holds the same bits

    ToyPeg toy;
    PlanarBoxScene& scene = toy.scene;
    scene.object_half_extents = {0.5 * peg_width, 0.5 * peg_length};
    scene.inertia = driven_body(solid_box(0.1, Vector3(peg_width, peg_width, peg_length)), ApparentInertia{});
    const double side_half = 0.5 * (block - 0.5 * hole_width);
    scene.obstacles = {
        {{-(0.5 * hole_width + side_half), -0.5 * hole_depth}, {side_half, 0.5 * hole_depth}},
        {{+(0.5 * hole_width + side_half), -0.5 * hole_depth}, {side_half, 0.5 * hole_depth}},
        {{0.0, floor_centre_z}, {block, floor_half}},
    };

    AssemblyTask& task = toy.task;
    task.name = "toy-peg";
    task.dof = DofProjection::planar3;
    task.start.position = Vector3(0.0, 0.0, 0.5 * peg_length + 0.015);
    task.goal.goal.position = Vector3(0.0, 0.0, -hole_depth + 0.5 * peg_length);
    task.goal.radius_m = 0.001;
    task.goal.rotation_length_m = 0.02;
    // All N particles must reach the goal and none may break the wrench
    // limit: a plan only covers the grasps it was made for, so every one of
    // them counts (with γ = 0.9 the rollout success drops from ~87 % to ~79 %).
    task.goal.fraction = 1.0;
    task.planner.min_surviving_fraction = 1.0;
    // The set point stays within 25 mm of the hole's axis, between 30 mm
    // below the surface and 35 mm above the start, tilted at most 0.2 rad.
    task.assembly.bounds.min_position_m = Vector3(-0.025, -1.0, -0.03);
    task.assembly.bounds.max_position_m = Vector3(0.025, 1.0, 0.06);
    task.assembly.bounds.max_rotation_rad = 0.2;
    task.sampler.max_linear_speed_mps = 0.05;
    task.sampler.max_angular_speed_radps = 0.3;
    task.sampler.min_duration_s = 0.05;
    task.sampler.max_duration_s = 0.8;
    task.cell_position_m = 0.005;
    task.cell_rotation_rad = 0.1;
    return toy;
}

}  // namespace aobest::analytic
