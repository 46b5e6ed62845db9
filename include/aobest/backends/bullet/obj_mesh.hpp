#pragma once
// Wavefront OBJ files as convex pieces, read with tinyobjloader (Debian's
// libtinyobjloader-dev), which only the `aobest::bullet` target links:
// meshes are read by the Bullet backend alone.
//
// Each object or group of the file (`o` / `g`) is one convex piece: its
// collision shape is the convex hull of the vertices its faces use. A
// concave part is brought as a decomposition into convex objects, e.g. the
// output of V-HACD or a CAD export of the part's convex bodies, in one file.

#include "aobest/errors.hpp"
#include "aobest/geometry/convex_piece.hpp"

#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace aobest {

namespace detail {

// tinyobjloader reads a vertex coordinate it cannot parse ("abc", "nan") as
// 0, so each `v` line is checked first: 3 to 7 tokens (x y z, optional w or
// colour), each a finite number.
inline void require_finite_obj_vertices(const std::string& path, const std::string& field) {
    std::ifstream file(path);
    std::string line;
    for (std::size_t number = 1; std::getline(file, line); ++number) {
        if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
        std::istringstream tokens(line.substr(2));
        std::size_t count = 0;
        for (std::string token; tokens >> token; ++count) {
            double value = 0.0;
            const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
            if (error != std::errc{} || end != token.data() + token.size() || !std::isfinite(value))
                refuse(field + ".path", "\"" + path + "\"",
                       "line " + std::to_string(number) + ": vertex coordinate '" + token + "' is not a finite number");
        }
        if (count < 3 || count > 7)
            refuse(field + ".path", "\"" + path + "\"",
                   "line " + std::to_string(number) + ": a vertex needs 3 coordinates, the line has " + std::to_string(count));
    }
}

}  // namespace detail

/// The convex pieces of the OBJ file `path`, vertices multiplied by `scale`
/// (1 for metres, 0.001 for millimetres) and placed at `pose`. Errors name
/// `field`, the file and what is wrong with it.
[[nodiscard]] inline std::vector<ConvexPiece> read_obj_pieces(const std::string& path, double scale, const Pose& pose,
                                                             const std::string& field) {
    if (!(scale > 0.0) || !std::isfinite(scale)) detail::refuse(field + ".scale", detail::describe(scale), "must be > 0");
    if (std::error_code error; !std::filesystem::is_regular_file(path, error))
        detail::refuse(field + ".path", "\"" + path + "\"", "is not a regular file one can read");
    detail::require_finite_obj_vertices(path, field);
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        std::string why = reader.Error();
        while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
        detail::refuse(field + ".path", "\"" + path + "\"", "cannot be read as an OBJ file: " + why);
    }
    const auto& positions = reader.GetAttrib().vertices;
    std::vector<ConvexPiece> pieces;
    for (const auto& shape : reader.GetShapes()) {
        std::set<int> used;
        for (const auto& index : shape.mesh.indices) used.insert(index.vertex_index);
        ConvexPiece piece{pose, {}};
        for (const int v : used) {
            const auto at = static_cast<std::size_t>(3 * v);
            piece.vertices.push_back(scale * Vector3(positions[at], positions[at + 1], positions[at + 2]));
        }
        if (piece.vertices.size() < 4)
            detail::refuse(field + ".path", "\"" + path + "\"",
                           "object \"" + shape.name + "\" has " + std::to_string(piece.vertices.size()) +
                               " vertices: a convex piece needs at least 4 that span a volume");
        pieces.push_back(std::move(piece));
    }
    if (pieces.empty()) detail::refuse(field + ".path", "\"" + path + "\"", "holds no faces");
    return pieces;
}

}  // namespace aobest
