#pragma once
// Mesh files as CAD exports them (STL binary or ASCII, PLY, OBJ, glTF and the
// other formats Assimp reads; Debian's libassimp-dev, linked by
// `aobest::meshes`), read as the closed surfaces they hold.
//
// An object is one connected closed surface: a file with several solids (OBJ
// objects, STL solids, glTF nodes, or simply disjoint shells) gives several
// objects. Vertices are welded by exact position (an STL repeats them per
// triangle), scaled to metres and moved through the file's own node
// transforms; the surface must be closed and consistently wound, so that it
// encloses a volume one can decompose and check (io/mesh_pieces.hpp). A
// surface wound inside out (every triangle facing inwards) is turned round.
// Every refusal names the scene-file member (`part.meshes[0].path`), the
// file, and the object.

#include "aobest/errors.hpp"
#include "aobest/geometry/triangle_mesh.hpp"
#include "aobest/io/scene_file.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

namespace aobest {

/// One closed surface of a mesh file, in metres, in the frame the scene
/// places the file at (`mesh.pose`).
struct MeshObject {
    std::string name;  ///< the file's name for it ("peg", "l-part#2"), for messages
    TriangleMesh mesh;
};

namespace detail {

[[noreturn]] inline void refuse_mesh(const MeshRef& ref, const std::string& why) {
    refuse(ref.field + ".path", "\"" + ref.path + "\"", why);
}

// Assimp reads a coordinate it cannot parse in a text format ("abc") as 0,
// so the coordinate lines of OBJ (`v x y z`) and ASCII STL (`vertex x y z`)
// are checked first: each token a finite number, 3 of them (OBJ may add w or
// a colour).
inline void require_finite_text_vertices(const MeshRef& ref) {
    std::ifstream file(ref.path, std::ios::binary);
    std::string line;
    if (!std::getline(file, line)) return;
    const std::string extension = std::filesystem::path(ref.path).extension().string();
    const bool obj = extension == ".obj" || extension == ".OBJ";
    const bool ascii_stl = !obj && line.rfind("solid", 0) == 0 && line.find('\0') == std::string::npos;
    if (!obj && !ascii_stl) return;
    const std::string keyword = obj ? "v" : "vertex";
    const std::size_t at_most = obj ? 7 : 3;
    std::size_t number = 1;
    do {
        std::istringstream tokens(line);
        std::string first;
        if (!(tokens >> first) || first != keyword) continue;
        std::size_t count = 0;
        for (std::string token; tokens >> token; ++count) {
            double value = 0.0;
            const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
            if (error != std::errc{} || end != token.data() + token.size() || !std::isfinite(value))
                refuse_mesh(ref, "line " + std::to_string(number) + ": vertex coordinate '" + token +
                                     "' is not a finite number");
        }
        if (count < 3 || count > at_most)
            refuse_mesh(ref, "line " + std::to_string(number) + ": a vertex needs 3 coordinates, the line has " +
                                 std::to_string(count));
    } while (++number, std::getline(file, line));
}

// Lengths for a reader, in millimetres to 4 digits: CAD parts are drawn in mm.
inline std::string describe_mm(double metres) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", metres * 1e3);
    return text;
}

inline std::string describe_point(const Vector3& p) {
    return "(" + describe_mm(p.x()) + ", " + describe_mm(p.y()) + ", " + describe_mm(p.z()) + ") mm";
}

// The triangles of `triangles` split into connected components (sharing a
// welded vertex), in order of first appearance.
inline std::vector<std::vector<std::array<int, 3>>> connected_components(std::size_t vertex_count,
                                                                          const std::vector<std::array<int, 3>>& triangles) {
    std::vector<std::size_t> parent(vertex_count);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    auto root = [&](std::size_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& t : triangles)
        for (int corner = 1; corner < 3; ++corner)
            parent[root(static_cast<std::size_t>(t[corner]))] = root(static_cast<std::size_t>(t[0]));
    std::map<std::size_t, std::size_t> component_of_root;
    std::vector<std::vector<std::array<int, 3>>> components;
    for (const auto& t : triangles) {
        const auto [it, added] = component_of_root.emplace(root(static_cast<std::size_t>(t[0])), components.size());
        if (added) components.emplace_back();
        components[it->second].push_back(t);
    }
    return components;
}

// Keeps only the vertices `mesh.triangles` use, renumbered in order of use.
inline void compact_vertices(TriangleMesh& mesh) {
    std::vector<int> renumbered(mesh.vertices.size(), -1);
    std::vector<Vector3> kept;
    for (auto& t : mesh.triangles)
        for (int& v : t) {
            int& to = renumbered[static_cast<std::size_t>(v)];
            if (to < 0) {
                to = static_cast<int>(kept.size());
                kept.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
            }
            v = to;
        }
    mesh.vertices = std::move(kept);
}

// A closed, consistently wound surface (geometry/triangle_mesh.hpp).
inline void require_closed(const MeshRef& ref, const MeshObject& object) {
    const EdgePairing pairing = edge_pairing(object.mesh.triangles);
    if (pairing.closed()) return;
    const auto& v = object.mesh.vertices;
    refuse_mesh(ref, "object \"" + object.name + "\" is not a closed, consistently wound surface: " +
                         std::to_string(pairing.open) + " edges without an opposite twin, " +
                         std::to_string(pairing.repeated) + " used twice the same way (the first from " +
                         describe_point(v[static_cast<std::size_t>(pairing.first->first)]) + " to " +
                         describe_point(v[static_cast<std::size_t>(pairing.first->second)]) +
                         "); export the part as one closed solid");
}

}  // namespace detail

/// The closed surfaces of the mesh file `ref.path`, scaled by `ref.scale` and
/// placed at `ref.pose`. Refuses, naming `ref.field`, the file and the
/// object: a file it cannot read, a non-finite coordinate, a surface that is
/// open, or one that encloses no volume.
[[nodiscard]] inline std::vector<MeshObject> read_mesh_file(const MeshRef& ref) {
    if (!(ref.scale > 0.0) || !std::isfinite(ref.scale))
        detail::refuse(ref.field + ".scale", detail::describe(ref.scale), "must be > 0");
    require_finite_entries(ref.field + ".position_m", ref.pose.position);
    require_finite_entries(ref.field + ".orientation", ref.pose.orientation.coeffs());
    if (std::error_code error; !std::filesystem::is_regular_file(ref.path, error))
        detail::refuse_mesh(ref, "is not a regular file one can read");
    detail::require_finite_text_vertices(ref);

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(ref.path, aiProcess_Triangulate | aiProcess_SortByPType);
    if (scene == nullptr || scene->mRootNode == nullptr)
        detail::refuse_mesh(ref, std::string("cannot be read as a mesh file: ") + importer.GetErrorString());

    // Each node's meshes, through the node transforms down to it, welded.
    std::vector<MeshObject> objects;
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> pending{{scene->mRootNode, aiMatrix4x4()}};
    while (!pending.empty()) {
        const auto [node, parent_transform] = pending.back();
        pending.pop_back();
        const aiMatrix4x4 transform = parent_transform * node->mTransformation;
        for (unsigned c = node->mNumChildren; c-- > 0;) pending.emplace_back(node->mChildren[c], transform);
        if (node->mNumMeshes == 0) continue;
        TriangleMesh welded;
        std::map<std::tuple<double, double, double>, int> index_of;
        for (unsigned m = 0; m < node->mNumMeshes; ++m) {
            const aiMesh& mesh = *scene->mMeshes[node->mMeshes[m]];
            if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines carry no surface
            std::vector<int> welded_index(mesh.mNumVertices);
            for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                const aiVector3D p = transform * mesh.mVertices[i];
                const Vector3 v = ref.scale * Vector3(p.x, p.y, p.z);
                if (!v.allFinite()) detail::refuse_mesh(ref, "a vertex coordinate is not a finite number");
                const auto [it, added] =
                    index_of.emplace(std::tuple(v.x(), v.y(), v.z()), static_cast<int>(welded.vertices.size()));
                if (added) welded.vertices.push_back(v);
                welded_index[i] = it->second;
            }
            for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
                const aiFace& face = mesh.mFaces[f];
                if (face.mNumIndices != 3) continue;
                const std::array<int, 3> t{welded_index[face.mIndices[0]], welded_index[face.mIndices[1]],
                                           welded_index[face.mIndices[2]]};
                if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) welded.triangles.push_back(t);  // welded away
            }
        }
        const std::string node_name = node->mName.length > 0 ? node->mName.C_Str() : "";
        const auto components = detail::connected_components(welded.vertices.size(), welded.triangles);
        for (std::size_t c = 0; c < components.size(); ++c) {
            MeshObject object;
            const std::string base = node_name.empty() ? "object " + std::to_string(objects.size() + 1) : node_name;
            object.name = components.size() == 1 ? base : base + "#" + std::to_string(c + 1);
            object.mesh.pose = ref.pose;
            object.mesh.vertices = welded.vertices;
            object.mesh.triangles = components[c];
            detail::compact_vertices(object.mesh);
            objects.push_back(std::move(object));
        }
    }
    if (objects.empty()) detail::refuse_mesh(ref, "holds no triangles");
    for (MeshObject& object : objects) {
        detail::require_closed(ref, object);
        double volume = enclosed_volume(object.mesh);
        if (volume < 0.0) {  // wound inside out: the same surface, turned round
            for (auto& t : object.mesh.triangles) std::swap(t[1], t[2]);
            volume = -volume;
        }
        Eigen::AlignedBox3d box;
        for (const Vector3& v : object.mesh.vertices) box.extend(v);
        const double size = box.sizes().maxCoeff();
        if (!(volume > 1e-9 * size * size * size))
            detail::refuse_mesh(ref, "object \"" + object.name + "\" encloses no volume (" + detail::describe(volume) +
                                         " m^3): it is flat; a part or fixture must be a solid");
    }
    return objects;
}

}  // namespace aobest
