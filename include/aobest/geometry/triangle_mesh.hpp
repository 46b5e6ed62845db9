#pragma once
// TriangleMesh: one closed surface of a part or of the environment, as read
// from a mesh file (io/mesh_file.hpp): vertices in the mesh's frame placed at
// `pose`, triangles wound counter-clockwise seen from outside. A backend
// takes it as a triangle mesh (a static fixture) or as the convex pieces it
// decomposes into (io/convex_pieces.hpp).

#include "aobest/geometry/pose.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace aobest {

struct TriangleMesh {
    Pose pose;
    std::vector<Vector3> vertices;
    std::vector<std::array<int, 3>> triangles;  ///< indices into `vertices`, outward winding
};

/// The volume a closed, outward-wound mesh encloses (m³): the divergence
/// theorem over its triangles, each a tetrahedron with the origin.
[[nodiscard]] inline double enclosed_volume(const TriangleMesh& mesh) {
    double six_volume = 0.0;
    for (const auto& t : mesh.triangles)
        six_volume += mesh.vertices[static_cast<std::size_t>(t[0])].dot(
            mesh.vertices[static_cast<std::size_t>(t[1])].cross(mesh.vertices[static_cast<std::size_t>(t[2])]));
    return six_volume / 6.0;
}

}  // namespace aobest
