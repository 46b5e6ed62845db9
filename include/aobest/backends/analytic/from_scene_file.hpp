#pragma once
// A planar scene from a scene file (io/scene_file.hpp): the x-z section of
// axis-aligned boxes at the start's y; the part must be one box at its centre of mass and the
// scene's DoF projection planar.

#include "aobest/backends/analytic/planar_box_engine.hpp"
#include "aobest/io/scene_file.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace aobest::analytic {

/// What the analytic backend cannot take of a scene (SceneRestriction): a DoF
/// projection other than "3d", meshes, a part of more than one box or off its
/// origin, a rotated box. Each refusal names the member, its value and the rule.
inline void require_supported(const SceneFile& file) {
    using aobest::detail::refuse;
    if (file.task.dof != DofProjection::planar3)
        refuse("dof", "\"" + std::string(to_string(file.task.dof)) + "\"",
               "cannot be used: the analytic backend is planar, it takes \"3d\" scenes only");
    file.require_no_meshes("analytic");
    if (file.part.size() != 1)
        refuse("part.boxes", std::to_string(file.part.size()) + " boxes",
               "cannot be used: the analytic backend takes a part of one box");
    const Vector3& centre = file.part[0].pose.position;
    if (!centre.isZero(0.0))
        refuse("part.boxes[0].position_m",
               "[" + aobest::detail::describe(centre.x()) + ", " + aobest::detail::describe(centre.y()) + ", " +
                   aobest::detail::describe(centre.z()) + "]",
               "cannot be used: the analytic backend takes the part's box at the part's origin, [0, 0, 0]");
    auto axis_aligned = [](const Box& b, const std::string& field) {
        const Vector3 r = rotation_log(b.pose.orientation);
        if (r.norm() == 0.0) return;
        // To six digits: read back from its quaternion, the rotation as
        // written differs in the last bits.
        char written[96];
        std::snprintf(written, sizeof written, "[%.6g, %.6g, %.6g]", r.x(), r.y(), r.z());
        refuse(field + ".rotation_rad", written,
               "cannot be used: the analytic backend takes axis-aligned boxes only, rotation_rad [0, 0, 0]");
    };
    axis_aligned(file.part[0], "part.boxes[0]");
    for (std::size_t i = 0; i < file.environment.size(); ++i)
        axis_aligned(file.environment[i], "environment.boxes[" + std::to_string(i) + "]");
}

[[nodiscard]] inline PlanarBoxScene scene_from(const SceneFile& file) {
    require_supported(file);
    PlanarBoxScene scene;
    scene.object_half_extents = {file.part[0].half_extents.x(), file.part[0].half_extents.z()};
    scene.inertia = file.driven_inertia();
    // The section is the plane the part moves in, y = the start's y: a box
    // beside it (the front and back walls of a hole) is not in the section.
    const double section_y = file.task.start.position.y();
    for (const Box& b : file.environment) {
        if (!(std::abs(b.pose.position.y() - section_y) < b.half_extents.y())) continue;
        scene.obstacles.push_back({{b.pose.position.x(), b.pose.position.z()}, {b.half_extents.x(), b.half_extents.z()}});
    }
    scene.time_step_s = file.time_step_s;
    scene.contact.friction = file.contact.friction;
    return scene;
}

}  // namespace aobest::analytic
