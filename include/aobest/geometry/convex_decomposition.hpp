#pragma once
// Convexity of a closed triangle mesh, and its exact decomposition into
// convex pieces.
//
// Concavity: how far the surface reaches beyond the plane of one of its own
// faces. A closed surface is convex exactly when no vertex lies outside the
// plane of any face, so the deepest such reach is the measure a refusal
// quotes ("reaches 10 mm beyond its face at ...").
//
// Decomposition: a binary space partition by the planes of the mesh's own
// faces (an autopartition). A cell that no face crosses lies wholly inside
// or wholly outside the solid; the inside cells are convex, interior-disjoint
// and together exactly the solid. Neighbouring cells whose union is convex
// are then merged. The pieces' vertices lie on the surface, so nothing is
// added to the part (a convex hull would fill an L's notch); the volume
// error left is rounding, and is reported.
//
// Why not HACD (Bullet's extras): it clusters surface triangles, and on CAD
// meshes with large flat faces most clusters are single faces whose hulls
// are flat (measured: a block with a round hole gave 75 clusters, most of
// zero volume).

#include "aobest/geometry/triangle_mesh.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

namespace aobest {

struct Concavity {
    double depth_m = 0.0;   ///< the farthest a vertex lies outside a face's plane (0 when convex)
    Vector3 vertex = Vector3::Zero();     ///< that vertex (mesh frame)
    Vector3 face_point = Vector3::Zero(); ///< the centroid of that face (mesh frame)
};

/// How far `mesh`'s vertices reach beyond the planes of its faces.
[[nodiscard]] inline Concavity measure_concavity(const TriangleMesh& mesh) {
    Concavity deepest;
    for (const auto& t : mesh.triangles) {
        const Vector3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Vector3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Vector3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        const Vector3 normal = (b - a).cross(c - a);
        const double length = normal.norm();
        if (!(length > 0.0)) continue;
        const Vector3 n = normal / length;
        for (const Vector3& v : mesh.vertices)
            if (const double reach = n.dot(v - a); reach > deepest.depth_m)
                deepest = {reach, v, (a + b + c) / 3.0};
    }
    return deepest;
}

struct ConvexDecomposition {
    std::vector<std::vector<Vector3>> pieces;  ///< each the vertices of one convex piece (mesh frame)
    double mesh_volume_m3 = 0.0;
    double pieces_volume_m3 = 0.0;  ///< their sum (the pieces are interior-disjoint)

    /// (pieces − mesh) / mesh: what the decomposition adds (> 0) or misses (< 0).
    [[nodiscard]] double volume_error() const { return (pieces_volume_m3 - mesh_volume_m3) / mesh_volume_m3; }
};

namespace detail {

struct Plane {
    Vector3 normal;   ///< unit, pointing out of the cell
    double offset;    ///< the cell is normal · x <= offset
};

// A convex cell as the intersection of half-spaces, with its vertices.
struct Cell {
    std::vector<Plane> planes;
    std::vector<Vector3> vertices;
    double volume = 0.0;
    Vector3 interior = Vector3::Zero();  ///< the mean of its vertices, strictly inside
};

// The cell's vertices (every triple of planes meeting at a point inside all
// the others), its volume, and the planes that bound it (at least three
// vertices on them); empty when the half-spaces leave no volume.
inline bool complete_cell(Cell& cell, double epsilon) {
    const auto& planes = cell.planes;
    std::vector<Vector3> vertices;
    for (std::size_t i = 0; i < planes.size(); ++i)
        for (std::size_t j = i + 1; j < planes.size(); ++j)
            for (std::size_t k = j + 1; k < planes.size(); ++k) {
                Eigen::Matrix3d m;
                m << planes[i].normal.transpose(), planes[j].normal.transpose(), planes[k].normal.transpose();
                if (std::abs(m.determinant()) < 1e-9) continue;
                const Vector3 x = m.partialPivLu().solve(Vector3(planes[i].offset, planes[j].offset, planes[k].offset));
                const bool inside = std::all_of(planes.begin(), planes.end(), [&](const Plane& p) {
                    return p.normal.dot(x) <= p.offset + epsilon;
                });
                if (inside && std::none_of(vertices.begin(), vertices.end(),
                                           [&](const Vector3& v) { return (v - x).norm() <= epsilon; }))
                    vertices.push_back(x);
            }
    if (vertices.size() < 4) return false;
    Vector3 interior = Vector3::Zero();
    for (const Vector3& v : vertices) interior += v;
    interior /= static_cast<double>(vertices.size());
    // Volume: each bounding face's polygon, fanned, as pyramids from the interior point.
    double volume = 0.0;
    std::vector<Plane> bounding;
    for (const Plane& p : planes) {
        std::vector<Vector3> on;
        for (const Vector3& v : vertices)
            if (std::abs(p.normal.dot(v) - p.offset) <= epsilon) on.push_back(v);
        const bool repeated = std::any_of(bounding.begin(), bounding.end(), [&](const Plane& q) {
            return (q.normal - p.normal).norm() <= 1e-6 && std::abs(q.offset - p.offset) <= epsilon;
        });
        if (on.size() < 3 || repeated) continue;
        bounding.push_back(p);
        Vector3 centre = Vector3::Zero();
        for (const Vector3& v : on) centre += v;
        centre /= static_cast<double>(on.size());
        const Vector3 u = (on[0] - centre).normalized();
        const Vector3 w = p.normal.cross(u);
        std::sort(on.begin(), on.end(), [&](const Vector3& a, const Vector3& b) {
            return std::atan2(w.dot(a - centre), u.dot(a - centre)) < std::atan2(w.dot(b - centre), u.dot(b - centre));
        });
        const double height = p.offset - p.normal.dot(interior);
        for (std::size_t i = 1; i + 1 < on.size(); ++i)
            volume += height * (on[i] - on[0]).cross(on[i + 1] - on[0]).norm() / 6.0;
    }
    if (!(volume > epsilon * epsilon * epsilon)) return false;
    cell.planes = std::move(bounding);
    cell.vertices = std::move(vertices);
    cell.volume = volume;
    cell.interior = interior;
    return true;
}

// Whether the triangle abc passes through the cell's interior (more than
// `epsilon` inside every bounding plane over an area): it is clipped to the
// shrunk cell.
inline bool crosses_interior(const Cell& cell, const Vector3& a, const Vector3& b, const Vector3& c, double epsilon) {
    std::vector<Vector3> polygon{a, b, c}, clipped;
    for (const Plane& p : cell.planes) {
        clipped.clear();
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const Vector3& from = polygon[i];
            const Vector3& to = polygon[(i + 1) % polygon.size()];
            const double s_from = p.normal.dot(from) - (p.offset - epsilon);
            const double s_to = p.normal.dot(to) - (p.offset - epsilon);
            if (s_from <= 0.0) clipped.push_back(from);
            if ((s_from < 0.0) != (s_to < 0.0) && s_from != s_to)
                clipped.push_back(from + (to - from) * (s_from / (s_from - s_to)));
        }
        polygon.swap(clipped);
        if (polygon.size() < 3) return false;
    }
    double twice_area = 0.0;
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
        twice_area += (polygon[i] - polygon[0]).cross(polygon[i + 1] - polygon[0]).norm();
    return twice_area > epsilon * epsilon;
}

// Whether the segment from `a` to `b` passes through the cell's interior
// (more than `epsilon` inside every bounding plane, over a length).
inline bool crosses_interior(const Cell& cell, const Vector3& a, const Vector3& b, double epsilon) {
    double enter = 0.0, leave = 1.0;
    for (const Plane& p : cell.planes) {
        const double s_a = p.normal.dot(a) - (p.offset - epsilon);
        const double s_b = p.normal.dot(b) - (p.offset - epsilon);
        if (s_a > 0.0 && s_b > 0.0) return false;
        if (s_a > 0.0) enter = std::max(enter, s_a / (s_a - s_b));
        if (s_b > 0.0) leave = std::min(leave, s_a / (s_a - s_b));
    }
    return (leave - enter) * (b - a).norm() > epsilon;
}

struct ReflexEdge {
    Vector3 from, to;
    Plane bisector;  ///< through the edge, halving the angle between its two faces
};

// The edges where the solid's angle exceeds 180°: the far vertex of one face
// lies in front of the other's plane. Longest first.
inline std::vector<ReflexEdge> reflex_edges(const TriangleMesh& mesh, double epsilon) {
    struct Side {
        Vector3 normal;
        Vector3 opposite;
    };
    std::map<std::pair<int, int>, Side> directed;
    for (const auto& t : mesh.triangles) {
        const Vector3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Vector3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Vector3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        const Vector3 n = (b - a).cross(c - a).normalized();
        if (!n.allFinite()) continue;
        for (int corner = 0; corner < 3; ++corner)
            directed[{t[corner], t[(corner + 1) % 3]}] = {n, mesh.vertices[static_cast<std::size_t>(t[(corner + 2) % 3])]};
    }
    std::vector<ReflexEdge> reflex;
    for (const auto& [edge, side] : directed) {
        if (edge.first > edge.second) continue;
        const auto twin = directed.find({edge.second, edge.first});
        if (twin == directed.end()) continue;
        const Vector3& a = mesh.vertices[static_cast<std::size_t>(edge.first)];
        const Vector3& b = mesh.vertices[static_cast<std::size_t>(edge.second)];
        if (side.normal.dot(twin->second.opposite - a) <= epsilon) continue;
        const Vector3 n = (side.normal - twin->second.normal).normalized();
        if (!n.allFinite()) continue;
        reflex.push_back({a, b, {n, n.dot(a)}});
    }
    std::stable_sort(reflex.begin(), reflex.end(), [](const ReflexEdge& x, const ReflexEdge& y) {
        return (x.to - x.from).squaredNorm() > (y.to - y.from).squaredNorm();
    });
    return reflex;
}

// The generalised winding number of a closed surface about `p`: 1 inside, 0
// outside (Van Oosterom and Strackee's solid angle of each triangle).
inline double winding_number(const TriangleMesh& mesh, const Vector3& p) {
    double solid_angle = 0.0;
    for (const auto& t : mesh.triangles) {
        const Vector3 a = mesh.vertices[static_cast<std::size_t>(t[0])] - p;
        const Vector3 b = mesh.vertices[static_cast<std::size_t>(t[1])] - p;
        const Vector3 c = mesh.vertices[static_cast<std::size_t>(t[2])] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        solid_angle += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
    }
    return solid_angle / (4.0 * std::numbers::pi);
}

// Two convex cells on either side of a shared plane have a convex union
// exactly when each one's vertices satisfy every other plane of the other:
// that intersection of half-spaces then equals the union.
inline bool merge_if_convex(const Cell& a, const Cell& b, Cell& merged, double epsilon) {
    auto same = [&](const Plane& p, const Plane& q) {
        return (p.normal - q.normal).norm() <= 1e-6 && std::abs(p.offset - q.offset) <= epsilon;
    };
    auto opposite = [&](const Plane& p, const Plane& q) { return same(p, Plane{-q.normal, -q.offset}); };
    const Plane* shared = nullptr;
    for (const Plane& p : a.planes)
        for (const Plane& q : b.planes)
            if (opposite(p, q)) shared = &p;
    if (shared == nullptr) return false;
    merged.planes.clear();
    auto keep_planes_holding = [&](const Cell& from, const Cell& other) {
        for (const Plane& p : from.planes) {
            if (same(p, *shared) || opposite(p, *shared)) continue;
            for (const Vector3& v : other.vertices)
                if (p.normal.dot(v) > p.offset + epsilon) return false;
            merged.planes.push_back(p);
        }
        return true;
    };
    return keep_planes_holding(a, b) && keep_planes_holding(b, a) && complete_cell(merged, epsilon);
}

}  // namespace detail

/// The convex pieces of the closed, outward-wound `mesh` (io/mesh_file.hpp
/// gives such meshes), exact up to rounding.
[[nodiscard]] inline ConvexDecomposition decompose_convex(const TriangleMesh& mesh) {
    using detail::Cell;
    using detail::Plane;
    Eigen::AlignedBox3d box;
    for (const Vector3& v : mesh.vertices) box.extend(v);
    // Coordinates come rounded to float by most mesh formats: faces meant
    // coplanar differ by ~1e-8 of the size, which must not cut slivers.
    const double epsilon = 1e-7 * box.diagonal().norm();

    struct Face {
        Vector3 a, b, c;
        Plane plane;
        double area;
    };
    std::vector<Face> faces;
    for (const auto& t : mesh.triangles) {
        Face f{mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
               mesh.vertices[static_cast<std::size_t>(t[2])], {}, 0.0};
        const Vector3 normal = (f.b - f.a).cross(f.c - f.a);
        f.area = normal.norm() / 2.0;
        if (!(f.area > 0.0)) continue;
        f.plane = {normal.normalized(), normal.normalized().dot(f.a)};
        faces.push_back(f);
    }
    // Larger faces first: their planes cut the most, which keeps the cells few.
    std::stable_sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.area > y.area; });
    const std::vector<detail::ReflexEdge> reflex = detail::reflex_edges(mesh, epsilon);

    Cell root;
    for (int axis = 0; axis < 3; ++axis) {
        Vector3 n = Vector3::Zero();
        n[axis] = 1.0;
        root.planes.push_back({n, box.max()[axis] + 10.0 * epsilon});
        root.planes.push_back({-n, -box.min()[axis] + 10.0 * epsilon});
    }
    detail::complete_cell(root, epsilon);

    // Reflex edges first, each by the plane through it that halves its
    // dihedral angle: around a round hole these are the radial planes, which
    // leave fat sectors where the faces' own planes would leave slivers
    // thinner than a collision margin. Then the faces' planes, until no face
    // crosses a cell.
    std::vector<Cell> inside;
    std::vector<Cell> pending{root};
    while (!pending.empty()) {
        Cell cell = std::move(pending.back());
        pending.pop_back();
        std::optional<Plane> cut;
        const auto edge = std::find_if(reflex.begin(), reflex.end(), [&](const detail::ReflexEdge& e) {
            return detail::crosses_interior(cell, e.from, e.to, epsilon);
        });
        if (edge != reflex.end()) {
            cut = edge->bisector;
        } else if (const auto face = std::find_if(faces.begin(), faces.end(), [&](const Face& f) {
                       return detail::crosses_interior(cell, f.a, f.b, f.c, epsilon);
                   });
                   face != faces.end()) {
            cut = face->plane;
        }
        if (!cut) {
            if (detail::winding_number(mesh, cell.interior) > 0.5) inside.push_back(std::move(cell));
            continue;
        }
        for (const Plane& side : {*cut, Plane{-cut->normal, -cut->offset}}) {
            Cell child;
            child.planes = cell.planes;
            child.planes.push_back(side);
            if (detail::complete_cell(child, epsilon)) pending.push_back(std::move(child));
        }
    }

    // Merge neighbours while a merge keeps the piece convex.
    for (bool merged_any = true; merged_any;) {
        merged_any = false;
        for (std::size_t i = 0; i < inside.size() && !merged_any; ++i)
            for (std::size_t j = i + 1; j < inside.size() && !merged_any; ++j) {
                Cell merged;
                if (detail::merge_if_convex(inside[i], inside[j], merged, epsilon)) {
                    inside[i] = std::move(merged);
                    inside.erase(inside.begin() + static_cast<std::ptrdiff_t>(j));
                    merged_any = true;
                }
            }
    }

    ConvexDecomposition result;
    result.mesh_volume_m3 = enclosed_volume(mesh);
    for (Cell& cell : inside) {
        result.pieces_volume_m3 += cell.volume;
        result.pieces.push_back(std::move(cell.vertices));
    }
    return result;
}

}  // namespace aobest
