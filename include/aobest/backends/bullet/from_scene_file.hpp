#pragma once
// A Bullet scene from a scene file (io/scene_file.hpp) and its section
// `contact.bullet` (backends/bullet/settings.hpp). Mesh files become convex
// pieces (io/mesh_pieces.hpp: convex objects as they are, concave ones cut
// into exact convex pieces), each checked against the collision margin here
// so that a refusal names the scene-file member and the file; with
// `contact.bullet.environment_mesh` "triangles", the environment's files
// become static triangle meshes instead (io/mesh_file.hpp's surfaces).

#include "aobest/backends/bullet/bullet_engine.hpp"
#include "aobest/backends/bullet/settings.hpp"
#include "aobest/io/mesh_pieces.hpp"
#include "aobest/io/scene_file.hpp"

#include <string>
#include <vector>

namespace aobest::bullet {

/// The Bullet scene of `file`; each concave mesh object's decomposition is
/// appended to `decompositions` when given (a tool prints them).
[[nodiscard]] inline BulletScene scene_from(const SceneFile& file,
                                            std::vector<MeshDecompositionReport>* decompositions = nullptr) {
    const BulletSettings settings = read_settings(file);
    BulletScene scene;
    if (settings.margin_m) scene.contact.margin_m = *settings.margin_m;
    auto pieces = [&](const std::vector<MeshRef>& meshes) {
        std::vector<ConvexPiece> out;
        for (const MeshRef& m : meshes) {
            MeshPieces read = convex_pieces_of(m);
            for (std::size_t k = 0; k < read.pieces.size(); ++k) {
                try {
                    (void)internal::hull_shape(read.pieces[k].vertices, scene.contact.margin_m);
                } catch (const InvalidInput&) {
                    detail::refuse_mesh(m, "convex piece " + std::to_string(k + 1) + " of " +
                                               std::to_string(read.pieces.size()) +
                                               " is thinner than twice the collision margin (contact.bullet.margin_m = " +
                                               detail::describe(scene.contact.margin_m) + " m)");
                }
                out.push_back(std::move(read.pieces[k]));
            }
            if (decompositions != nullptr)
                decompositions->insert(decompositions->end(), read.decompositions.begin(), read.decompositions.end());
        }
        return out;
    };
    scene.object = file.part;
    scene.object_pieces = pieces(file.part_meshes);
    std::vector<Vector3> part_points;
    for (const ConvexPiece& p : scene.object_pieces)
        for (const Vector3& v : p.vertices) part_points.push_back(p.pose.position + p.pose.orientation * v);
    scene.inertia = file.driven_inertia(part_points);
    scene.environment = file.environment;
    if (settings.environment_mesh == EnvironmentMesh::triangles) {
        for (const MeshRef& m : file.environment_meshes)
            for (MeshObject& object : read_mesh_file(m)) scene.environment_meshes.push_back(std::move(object.mesh));
    } else {
        scene.environment_pieces = pieces(file.environment_meshes);
    }
    scene.dof = file.task.dof;
    scene.time_step_s = file.time_step_s;
    scene.contact.object_friction = file.contact.friction;  // Bullet multiplies: μ · 1
    scene.contact.environment_friction = 1.0;
    if (settings.solver_iterations) scene.contact.solver_iterations = static_cast<int>(*settings.solver_iterations);
    return scene;
}

}  // namespace aobest::bullet
