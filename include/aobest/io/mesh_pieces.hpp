#pragma once
// A scene's mesh file as the convex pieces a rigid-body engine collides
// (Bullet's hulls): each convex object of the file is one piece; an object
// that is not convex is cut into exact convex pieces
// (geometry/convex_decomposition.hpp) or, when the scene says
// `"concave": "refuse"`, refused with its concavity. Never hulled: a hull
// would fill an L's notch or a fixture's hole.
//
// Decompositions are kept beside the mesh file, as FILE.pieces.json, keyed by
// the file's bytes and scale, so the next run reads them instead of cutting
// again; what a run reads from there is bit for bit what it would compute.
// A kept file that does not match (the mesh changed, another scale, another
// format version) is recomputed and replaced; one that cannot be written is
// said in the report and the run goes on.

#include "aobest/errors.hpp"
#include "aobest/geometry/convex_decomposition.hpp"
#include "aobest/geometry/convex_piece.hpp"
#include "aobest/io/mesh_file.hpp"
#include "aobest/io/scene_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace aobest {

/// What was done to one object that is not convex.
struct MeshDecompositionReport {
    std::string field;   ///< the scene-file member, e.g. "part.meshes[0]"
    std::string path;    ///< the mesh file
    std::string object;  ///< the object's name in the file
    double concavity_m = 0.0;   ///< geometry/convex_decomposition.hpp's measure
    std::size_t pieces = 0;
    double volume_error = 0.0;  ///< (pieces − mesh) / mesh volume
    bool from_kept_file = false;
    std::string kept_file;      ///< where the pieces are kept
    std::string not_kept_because;  ///< empty when kept

    /// One line for a user: what was cut, into how much, how exactly.
    [[nodiscard]] std::string sentence() const {
        char figures[160];
        std::snprintf(figures, sizeof figures, "reaches %.3g mm beyond its own faces; %zu convex pieces, volume error %.2g %%",
                      concavity_m * 1e3, pieces, volume_error * 100.0);
        std::string where = from_kept_file ? " (read from " + kept_file + ")"
                            : not_kept_because.empty() ? " (kept in " + kept_file + ")"
                                                       : " (not kept: " + not_kept_because + ")";
        return field + " \"" + path + "\": object \"" + object + "\" is not convex (" + figures + ")" + where;
    }
};

struct MeshPieces {
    std::vector<ConvexPiece> pieces;
    std::vector<MeshDecompositionReport> decompositions;
};

/// Objects whose surface lies within this of every face plane are convex
/// (a CAD export rounds coordinates to float, ~1e-8 m at our sizes).
inline constexpr double convex_tolerance_m = 1e-6;

namespace detail {

inline constexpr int kept_pieces_version = 1;

inline std::string file_fingerprint(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bit
    for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
        hash ^= static_cast<unsigned char>(*it);
        hash *= 1099511628211ull;
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

struct KeptPieces {
    std::vector<std::vector<Vector3>> pieces;
    double volume_error = 0.0;
};

// The kept pieces of `object`, if the kept file is of this mesh at this scale.
inline std::optional<KeptPieces> read_kept_pieces(const std::string& kept, const std::string& fingerprint, double scale,
                                                  const std::string& object) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(kept, error)) return std::nullopt;
    std::ifstream in(kept);
    try {
        const nlohmann::json file = nlohmann::json::parse(in);
        if (file.at("version").get<int>() != kept_pieces_version || file.at("source").get<std::string>() != fingerprint ||
            file.at("scale").get<double>() != scale)
            return std::nullopt;
        for (const auto& o : file.at("objects")) {
            if (o.at("name").get<std::string>() != object) continue;
            KeptPieces kept_pieces;
            kept_pieces.volume_error = o.at("volume_error").get<double>();
            auto& pieces = kept_pieces.pieces;
            for (const auto& piece : o.at("pieces")) {
                auto& vertices = pieces.emplace_back();
                for (const auto& v : piece) {
                    vertices.emplace_back(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>());
                    if (!vertices.back().allFinite()) return std::nullopt;
                }
                if (vertices.size() < 4) return std::nullopt;
            }
            if (pieces.empty() || !std::isfinite(kept_pieces.volume_error)) return std::nullopt;
            return kept_pieces;
        }
    } catch (const nlohmann::json::exception&) {
    }
    return std::nullopt;
}

// Writes every decomposed object's pieces; returns why not, or "".
inline std::string write_kept_pieces(const std::string& kept, const std::string& fingerprint, double scale,
                                     const std::vector<std::pair<std::string, KeptPieces>>& objects) {
    nlohmann::json file{{"format", "aobest convex pieces of a mesh file"},
                        {"version", kept_pieces_version},
                        {"source", fingerprint},
                        {"scale", scale},
                        {"objects", nlohmann::json::array()}};
    for (const auto& [name, kept_pieces] : objects) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& piece : kept_pieces.pieces) {
            nlohmann::json vertices = nlohmann::json::array();
            for (const Vector3& v : piece) vertices.push_back({v.x(), v.y(), v.z()});
            list.push_back(std::move(vertices));
        }
        file["objects"].push_back(
            {{"name", name}, {"volume_error", kept_pieces.volume_error}, {"pieces", std::move(list)}});
    }
    const std::string temporary = kept + ".tmp";
    {
        std::ofstream out(temporary);
        if (!(out << file.dump() << '\n')) return "cannot write " + temporary;
    }
    std::error_code error;
    std::filesystem::rename(temporary, kept, error);
    if (error) {
        std::filesystem::remove(temporary, error);
        return "cannot replace " + kept;
    }
    return "";
}

}  // namespace detail

/// The convex pieces of the mesh file `ref`, placed at `ref.pose`, and a
/// report for each object that had to be cut. Refuses (naming `ref.field`,
/// the file and the object) what io/mesh_file.hpp refuses, and a concave
/// object when `ref.concave` is `refuse`.
[[nodiscard]] inline MeshPieces convex_pieces_of(const MeshRef& ref) {
    const std::vector<MeshObject> objects = read_mesh_file(ref);
    const std::string kept = ref.path + ".pieces.json";
    const std::string fingerprint = detail::file_fingerprint(ref.path);
    MeshPieces out;
    std::vector<std::pair<std::string, detail::KeptPieces>> decomposed;
    bool all_from_kept_file = true;
    for (const MeshObject& object : objects) {
        const Concavity concavity = measure_concavity(object.mesh);
        if (concavity.depth_m <= convex_tolerance_m) {
            out.pieces.push_back({ref.pose, object.mesh.vertices});
            continue;
        }
        if (ref.concave == ConcavePolicy::refuse)
            detail::refuse_mesh(ref, "object \"" + object.name + "\" is not convex: its vertex at " +
                                         detail::describe_point(concavity.vertex) + " lies " +
                                         detail::describe_mm(concavity.depth_m) + " mm outside the plane of its face at " +
                                         detail::describe_point(concavity.face_point) +
                                         " (\"concave\": \"refuse\"; \"decompose\" cuts it into convex pieces)");
        MeshDecompositionReport report;
        report.field = ref.field;
        report.path = ref.path;
        report.object = object.name;
        report.concavity_m = concavity.depth_m;
        report.kept_file = kept;
        detail::KeptPieces pieces;
        if (auto read = detail::read_kept_pieces(kept, fingerprint, ref.scale, object.name)) {
            pieces = std::move(*read);
            report.from_kept_file = true;
        } else {
            ConvexDecomposition cut = decompose_convex(object.mesh);
            pieces = {std::move(cut.pieces), cut.volume_error()};
            all_from_kept_file = false;
        }
        report.pieces = pieces.pieces.size();
        report.volume_error = pieces.volume_error;
        for (const auto& piece : pieces.pieces) out.pieces.push_back({ref.pose, piece});
        decomposed.emplace_back(object.name, std::move(pieces));
        out.decompositions.push_back(std::move(report));
    }
    if (!decomposed.empty() && !all_from_kept_file) {
        const std::string why = detail::write_kept_pieces(kept, fingerprint, ref.scale, decomposed);
        for (auto& report : out.decompositions) report.not_kept_because = why;
    }
    return out;
}

}  // namespace aobest
