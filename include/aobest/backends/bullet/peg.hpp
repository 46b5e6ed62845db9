#pragma once
// The paper's Peg benchmark on Bullet, in 3 DoF (x, z, rotation about y) or
// 5 DoF (spin about the peg's axis locked): a 10 mm square peg, 50 mm long,
// 0.1 kg, into a 10.5 mm square hole 25 mm deep (0.5 mm and 5 % wider, the
// paper's figures; dimensions proposed in shared/SCENES.md). No chamfer.
// Grasp noise σ = 2.5 mm and 0.015 rad per free axis, ten times the
// clearance per side.

#include "aobest/backends/bullet/bullet_engine.hpp"
#include "aobest/models/assembly_task.hpp"
#include "aobest/models/impedance.hpp"

#include <limits>

namespace aobest::bullet {

struct PegProblem {
    BulletScene scene;
    AssemblyTask task;
};

[[nodiscard]] inline PegProblem peg(DofProjection dof) {
    constexpr double peg_width = 0.010;
    constexpr double peg_length = 0.050;
    constexpr double hole_half = 0.00525;
    constexpr double hole_depth = 0.025;
    constexpr double half = 0.060;  // half-width of the fixture

    PegProblem p;
    BulletScene& scene = p.scene;
    scene.dof = dof;
    scene.object = {{Pose{}, Vector3(0.5 * peg_width, 0.5 * peg_width, 0.5 * peg_length)}};
    scene.inertia = driven_body(solid_box(0.1, Vector3(peg_width, peg_width, peg_length)), ApparentInertia{});
    auto block = [](double x0, double x1, double y0, double y1, double z0, double z1) {
        return Box{Pose{Vector3(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)), Eigen::Quaterniond::Identity()},
                   Vector3(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * (z1 - z0))};
    };
    scene.environment = {
        block(-half, -hole_half, -half, half, -hole_depth, 0.0),            // -x side
        block(hole_half, half, -half, half, -hole_depth, 0.0),              // +x side
        block(-hole_half, hole_half, -half, -hole_half, -hole_depth, 0.0),  // -y side
        block(-hole_half, hole_half, hole_half, half, -hole_depth, 0.0),    // +y side
        block(-half, half, -half, half, -hole_depth - 0.010, -hole_depth),  // floor of the hole
    };

    AssemblyTask& task = p.task;
    task.name = dof == DofProjection::planar3 ? "peg-3d" : "peg-5d";
    task.dof = dof;
    task.start.position = Vector3(0.0, 0.0, 0.5 * peg_length + 0.015);
    task.goal.goal.position = Vector3(0.0, 0.0, -hole_depth + 0.5 * peg_length);
    task.goal.radius_m = 0.001;
    task.goal.rotation_length_m = 0.02;
    task.goal.fraction = 1.0;
    task.planner.min_surviving_fraction = 1.0;
    task.assembly.bounds.min_position_m = Vector3(-0.025, -0.025, -0.03);
    task.assembly.bounds.max_position_m = Vector3(0.025, 0.025, 0.06);
    task.assembly.bounds.max_rotation_rad = 0.2;
    task.sampler.dof = dof;
    task.sampler.max_linear_speed_mps = 0.05;
    task.sampler.max_angular_speed_radps = 0.3;
    task.sampler.min_duration_s = 0.05;
    task.sampler.max_duration_s = 0.8;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const AxisMask free = free_axes(dof);
    const double sizes[6] = {0.005, 0.005, 0.005, 0.1, 0.1, 0.1};
    for (int a = 0; a < 6; ++a) task.cell_size[a] = free[static_cast<std::size_t>(a)] ? sizes[a] : inf;
    return p;
}

}  // namespace aobest::bullet
