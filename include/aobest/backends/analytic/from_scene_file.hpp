#pragma once
// A planar scene from a scene file (io/scene_file.hpp): the x-z section of
// axis-aligned boxes at the start's y; the part must be one box at its centre of mass and the
// scene's DoF projection planar.

#include "aobest/backends/analytic/planar_box_engine.hpp"
#include "aobest/io/scene_file.hpp"

#include <cmath>
#include <string>

namespace aobest::analytic {

[[nodiscard]] inline PlanarBoxScene scene_from(const SceneFile& file) {
    if (file.task.dof != DofProjection::planar3)
        detail::refuse("dof", std::string(to_string(file.task.dof)), "must be \"3d\" for the analytic backend");
    file.require_no_meshes("analytic");
    auto axis_aligned = [](const Box& b, const std::string& field) {
        if (rotation_log(b.pose.orientation).norm() != 0.0)
            detail::refuse(field + ".rotation_rad", detail::describe(rotation_log(b.pose.orientation).norm()),
                           "must be 0: the analytic backend takes axis-aligned boxes");
    };
    if (file.part.size() != 1 || !file.part[0].pose.position.isZero(0.0))
        detail::refuse("part.boxes", std::to_string(file.part.size()) + " boxes",
                       "must be one box at the part's origin for the analytic backend");
    axis_aligned(file.part[0], "part.boxes[0]");
    PlanarBoxScene scene;
    scene.object_half_extents = {file.part[0].half_extents.x(), file.part[0].half_extents.z()};
    scene.inertia = file.driven_inertia();
    // The section is the plane the part moves in, y = the start's y: a box
    // beside it (the front and back walls of a hole) is not in the section.
    const double section_y = file.task.start.position.y();
    for (std::size_t i = 0; i < file.environment.size(); ++i) {
        const Box& b = file.environment[i];
        axis_aligned(b, "environment.boxes[" + std::to_string(i) + "]");
        if (!(std::abs(b.pose.position.y() - section_y) < b.half_extents.y())) continue;
        scene.obstacles.push_back({{b.pose.position.x(), b.pose.position.z()}, {b.half_extents.x(), b.half_extents.z()}});
    }
    scene.time_step_s = file.time_step_s;
    scene.contact.friction = file.contact.friction;
    return scene;
}

}  // namespace aobest::analytic
