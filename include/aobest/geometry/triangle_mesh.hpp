#pragma once
// TriangleMesh: one closed surface of a part or of the environment, as read
// from a mesh file (io/mesh_file.hpp): vertices in the mesh's frame placed at
// `pose`, triangles wound counter-clockwise seen from outside. A backend
// takes it as a triangle mesh (a static fixture) or as the convex pieces it
// decomposes into (io/convex_pieces.hpp).

#include "aobest/geometry/pose.hpp"

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <utility>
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

/// How `triangles` pair their edges: a closed, consistently wound surface
/// uses each directed edge once and its reverse once.
struct EdgePairing {
    std::size_t open = 0;      ///< directed edges without their reverse
    std::size_t repeated = 0;  ///< directed edges used more than once
    std::optional<std::pair<int, int>> first;  ///< the first edge that is either, in index order

    [[nodiscard]] bool closed() const noexcept { return !first; }
};

[[nodiscard]] inline EdgePairing edge_pairing(const std::vector<std::array<int, 3>>& triangles) {
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : triangles)
        for (std::size_t corner = 0; corner < 3; ++corner) ++directed[{t[corner], t[(corner + 1) % 3]}];
    EdgePairing pairing;
    for (const auto& [edge, uses] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        const bool paired = reverse != directed.end() && reverse->second == 1;
        if (uses == 1 && paired) continue;
        (uses > 1 ? pairing.repeated : pairing.open) += 1;
        if (!pairing.first) pairing.first = edge;
    }
    return pairing;
}

}  // namespace aobest
