#pragma once
// A Bullet scene from a scene file (io/scene_file.hpp) and its section
// `contact.bullet` (backends/bullet/settings.hpp); mesh files are read here,
// each object of an OBJ file one convex piece (backends/bullet/obj_mesh.hpp).

#include "aobest/backends/bullet/bullet_engine.hpp"
#include "aobest/backends/bullet/obj_mesh.hpp"
#include "aobest/backends/bullet/settings.hpp"
#include "aobest/io/scene_file.hpp"

#include <vector>

namespace aobest::bullet {

[[nodiscard]] inline BulletScene scene_from(const SceneFile& file) {
    auto pieces = [](const std::vector<MeshRef>& meshes) {
        std::vector<ConvexPiece> out;
        for (const MeshRef& m : meshes)
            for (ConvexPiece& p : read_obj_pieces(m.path, m.scale, m.pose, m.field)) out.push_back(std::move(p));
        return out;
    };
    const BulletSettings settings = read_settings(file);
    BulletScene scene;
    scene.object = file.part;
    scene.object_pieces = pieces(file.part_meshes);
    std::vector<Vector3> part_points;
    for (const ConvexPiece& p : scene.object_pieces)
        for (const Vector3& v : p.vertices) part_points.push_back(p.pose.position + p.pose.orientation * v);
    scene.inertia = file.driven_inertia(part_points);
    scene.environment = file.environment;
    scene.environment_pieces = pieces(file.environment_meshes);
    scene.dof = file.task.dof;
    scene.time_step_s = file.time_step_s;
    if (settings.margin_m) scene.contact.margin_m = *settings.margin_m;
    scene.contact.object_friction = file.contact.friction;  // Bullet multiplies: μ · 1
    scene.contact.environment_friction = 1.0;
    if (settings.solver_iterations) scene.contact.solver_iterations = static_cast<int>(*settings.solver_iterations);
    return scene;
}

}  // namespace aobest::bullet
