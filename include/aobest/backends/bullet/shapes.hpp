#pragma once
// How the Bullet backend turns geometry into collision shapes that are cheap
// to collide (bullet_engine.hpp builds the worlds from them):
//  - `fit_primitive`: a convex piece whose points are a box or a right
//    circular cylinder within a tolerance becomes Bullet's own btBoxShape or
//    btCylinderShape, whose pairs cost a fraction of a hull's (box-box has its
//    own algorithm; a cylinder's support point is closed-form where a hull's
//    scans every vertex in each GJK iteration);
//  - `simplified_hull`: hull vertices whose removal moves the hull's surface
//    by less than a tolerance are dropped (GJK's support scans fewer);
//  - `check_triangle_mesh` and `TriangleMeshShape`: a closed environment
//    mesh as one btBvhTriangleMeshShape, its internal edges corrected
//    (btAdjustInternalEdgeContacts) so a part sliding over a flat meshed face
//    does not catch on the edges between its triangles.

#include "aobest/errors.hpp"
#include "aobest/geometry/convex_piece.hpp"
#include "aobest/geometry/pose.hpp"
#include "aobest/geometry/triangle_mesh.hpp"

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btTriangleInfoMap.h>
#include <btBulletCollisionCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aobest::bullet {

/// A Bullet primitive that stands for a convex piece: `pose` is the
/// primitive's frame in the piece's frame (a cylinder's axis is its z).
struct PrimitiveFit {
    enum class Kind { box, cylinder };
    Kind kind = Kind::box;
    Pose pose;
    Vector3 half_extents = Vector3::Zero();  ///< box: along its axes; cylinder: (radius, radius, half height)
    double deviation_m = 0.0;  ///< bound on the distance between the piece's hull and the primitive's surface
};

namespace internal {

/// The convex hull of some points: Bullet's topology (edges, faces) and
/// its vertices as the input points themselves (Bullet's own vertices are
/// rounded through its integer arithmetic, by up to 1e-5 of the extent).
struct Hull {
    btConvexHullComputer topology;
    std::vector<Vector3> vertices;
};

/// The convex hull of `points` (no shrinking), or none if it has no volume.
inline std::optional<Hull> convex_hull(const std::vector<Vector3>& points) {
    std::vector<double> coords;
    coords.reserve(3 * points.size());
    for (const Vector3& v : points) coords.insert(coords.end(), {v.x(), v.y(), v.z()});
    btConvexHullComputer hull;
    if (hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()), 0.0,
                     0.0) < 0.0 ||
        hull.vertices.size() < 4 || hull.faces.size() < 4)
        return std::nullopt;
    Hull out{hull, {}};
    for (int i = 0; i < hull.vertices.size(); ++i)
        out.vertices.push_back(points[static_cast<std::size_t>(hull.original_vertex_index[i])]);
    return out;
}

inline const Vector3& vertex(const Hull& hull, int i) { return hull.vertices[static_cast<std::size_t>(i)]; }

/// The vertex indices of `face` of `hull`, in order around it.
inline std::vector<int> face_vertices(const Hull& h, int face) {
    const btConvexHullComputer& hull = h.topology;
    std::vector<int> out;
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[face]];
    const btConvexHullComputer::Edge* e = first;
    do {
        out.push_back(e->getSourceVertex());
        e = e->getNextEdgeOfFace();
    } while (e != first && out.size() <= static_cast<std::size_t>(hull.vertices.size()));
    return out;
}

/// Offsets far below the tolerance are rounding (a centred piece's mean of
/// cosines is 1e-19, not 0): the fit is snapped to the piece's own frame so
/// that a centred, aligned primitive needs no compound around it.
inline void snap_to_frame(PrimitiveFit& fit, double tolerance) {
    const double tiny = 1e-6 * tolerance;
    if (fit.pose.position.norm() < tiny) fit.pose.position.setZero();
    if (fit.pose.orientation.angularDistance(Eigen::Quaterniond::Identity()) * fit.half_extents.maxCoeff() < tiny)
        fit.pose.orientation = Eigen::Quaterniond::Identity();
}

/// A box, from the three edges at one of the hull's corners. The hull lies
/// inside the box the points span along those axes; the box lies within
/// `d` of the hull when each of its corners is within `d` of a hull vertex
/// (a point of the box is a convex combination of corners), so that `d` is
/// the deviation.
inline std::optional<PrimitiveFit> fit_box(const Hull& h, double tolerance) {
    const btConvexHullComputer& hull = h.topology;
    for (int corner = 0; corner < hull.vertices.size(); ++corner) {
        std::vector<Vector3> axes;
        const btConvexHullComputer::Edge* first = &hull.edges[0];
        for (int e = 0; e < hull.edges.size(); ++e)
            if (hull.edges[e].getSourceVertex() == corner) {
                first = &hull.edges[e];
                break;
            }
        const btConvexHullComputer::Edge* e = first;
        do {
            axes.push_back((vertex(h, e->getTargetVertex()) - vertex(h, corner)).normalized());
            e = e->getNextEdgeOfVertex();
        } while (e != first && axes.size() <= 3);
        if (axes.size() != 3 || std::abs(axes[0].dot(axes[1])) > 1e-2 || std::abs(axes[1].dot(axes[2])) > 1e-2 ||
            std::abs(axes[2].dot(axes[0])) > 1e-2)
            continue;  // not a box's corner
        // Each world axis takes the box axis nearest it, pointing its way, so
        // an aligned box gets the identity rotation.
        Eigen::Matrix3d rotation;
        std::array<bool, 3> used{};
        for (int w = 0; w < 3; ++w) {
            int best = -1;
            for (int a = 0; a < 3; ++a)
                if (!used[static_cast<std::size_t>(a)] &&
                    (best < 0 || std::abs(axes[static_cast<std::size_t>(a)][w]) >
                                     std::abs(axes[static_cast<std::size_t>(best)][w])))
                    best = a;
            used[static_cast<std::size_t>(best)] = true;
            const Vector3& axis = axes[static_cast<std::size_t>(best)];
            rotation.col(w) = axis[w] < 0.0 ? (-axis).eval() : axis;
        }
        // Orthonormal (the edges of a box within tolerance are nearly so).
        rotation.col(1) -= rotation.col(0).dot(rotation.col(1)) * rotation.col(0);
        rotation.col(0).normalize();
        rotation.col(1) -= rotation.col(0).dot(rotation.col(1)) * rotation.col(0);
        rotation.col(1).normalize();
        rotation.col(2) = rotation.col(0).cross(rotation.col(1));
        Vector3 lo = Vector3::Constant(1e300), hi = Vector3::Constant(-1e300);
        for (int i = 0; i < hull.vertices.size(); ++i) {
            const Vector3 local = rotation.transpose() * vertex(h, i);
            lo = lo.cwiseMin(local);
            hi = hi.cwiseMax(local);
        }
        double deviation = 0.0;
        for (int k = 0; k < 8; ++k) {
            const Vector3 box_corner =
                rotation * Vector3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
            double nearest = 1e300;
            for (int i = 0; i < hull.vertices.size(); ++i)
                nearest = std::min(nearest, (vertex(h, i) - box_corner).norm());
            deviation = std::max(deviation, nearest);
        }
        if (!(deviation <= tolerance)) return std::nullopt;  // the best corner frame is the box's or none is
        PrimitiveFit fit;
        fit.kind = PrimitiveFit::Kind::box;
        fit.pose = Pose{rotation * (0.5 * (lo + hi)), Eigen::Quaterniond(rotation).normalized()};
        fit.half_extents = 0.5 * (hi - lo);
        fit.deviation_m = deviation;
        snap_to_frame(fit, tolerance);
        return fit;
    }
    return std::nullopt;
}

/// A right circular cylinder, its axis the normal of the hull's face with the
/// most vertices: every vertex must lie on one of two caps across that axis
/// (height off by h) and on one circle about the axis (radius off by ρ); the
/// polygon between neighbouring vertices falls short of the circle by its
/// sagitta s. The deviation is max(h, ρ + s).
inline std::optional<PrimitiveFit> fit_cylinder(const Hull& hull, double tolerance) {
    std::vector<int> cap_vertices;
    for (int f = 0; f < hull.topology.faces.size(); ++f)
        if (auto v = face_vertices(hull, f); v.size() > cap_vertices.size()) cap_vertices = std::move(v);
    if (cap_vertices.size() < 5) return std::nullopt;
    Vector3 axis = Vector3::Zero(), centre = Vector3::Zero();  // Newell's normal, the vertices' mean
    for (std::size_t i = 0; i < cap_vertices.size(); ++i) {
        const Vector3 a = vertex(hull, cap_vertices[i]);
        const Vector3 b = vertex(hull, cap_vertices[(i + 1) % cap_vertices.size()]);
        axis += a.cross(b);
        centre += a;
    }
    axis.normalize();
    Eigen::Index major = 0;
    axis.cwiseAbs().maxCoeff(&major);
    if (axis[major] < 0.0) axis = -axis;
    centre /= static_cast<double>(cap_vertices.size());
    double lo = 1e300, hi = -1e300;
    for (const Vector3& v : hull.vertices) {
        const double h = axis.dot(v - centre);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
    }
    double height_off = 0.0, radius_lo = 1e300, radius_hi = 0.0;
    const Vector3 u = axis.unitOrthogonal(), w = axis.cross(u);
    std::array<std::vector<double>, 2> angles;  // of the vertices on each cap
    for (const Vector3& v : hull.vertices) {
        const Vector3 d = v - centre;
        const double h = axis.dot(d);
        const bool top = hi - h < h - lo;
        height_off = std::max(height_off, top ? hi - h : h - lo);
        const Vector3 radial = d - h * axis;
        radius_lo = std::min(radius_lo, radial.norm());
        radius_hi = std::max(radius_hi, radial.norm());
        angles[top].push_back(std::atan2(radial.dot(w), radial.dot(u)));
    }
    const double radius = 0.5 * (radius_lo + radius_hi);
    double widest_gap = 0.0;
    for (auto& a : angles) {
        if (a.size() < 3) return std::nullopt;
        std::sort(a.begin(), a.end());
        widest_gap = std::max(widest_gap, a.front() + 2.0 * std::numbers::pi - a.back());
        for (std::size_t i = 1; i < a.size(); ++i) widest_gap = std::max(widest_gap, a[i] - a[i - 1]);
    }
    const double sagitta = radius * (1.0 - std::cos(0.5 * widest_gap));
    const double deviation = std::max(height_off, 0.5 * (radius_hi - radius_lo) + sagitta);
    if (!(deviation <= tolerance)) return std::nullopt;
    PrimitiveFit fit;
    fit.kind = PrimitiveFit::Kind::cylinder;
    fit.pose = Pose{centre + 0.5 * (lo + hi) * axis, Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), axis)};
    fit.half_extents = Vector3(radius, radius, 0.5 * (hi - lo));
    fit.deviation_m = deviation;
    snap_to_frame(fit, tolerance);
    return fit;
}

/// Distance from `p` to the triangle (a, b, c) (Ericson, Real-Time Collision
/// Detection, 5.1.5: the closest point by Voronoi regions).
inline double point_triangle_distance(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c) {
    const Vector3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return ap.norm();
    const Vector3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return bp.norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
    const Vector3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return cp.norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
    const double denom = 1.0 / (va + vb + vc);
    return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// Distance from `p` to the surface of `hull` (faces fanned into triangles).
inline double distance_to_surface(const Hull& hull, const Vector3& p) {
    double nearest = 1e300;
    for (int f = 0; f < hull.topology.faces.size(); ++f) {
        const std::vector<int> v = face_vertices(hull, f);
        for (std::size_t i = 1; i + 1 < v.size(); ++i)
            nearest = std::min(nearest, point_triangle_distance(p, vertex(hull, v[0]), vertex(hull, v[i]),
                                                                vertex(hull, v[i + 1])));
    }
    return nearest;
}

}  // namespace internal

/// Bullet's box or cylinder for the convex hull of `points` if one lies
/// within `tolerance_m` of it (boxes are tried first), else none.
[[nodiscard]] inline std::optional<PrimitiveFit> fit_primitive(const std::vector<Vector3>& points, double tolerance_m) {
    const auto hull = internal::convex_hull(points);
    if (!hull) return std::nullopt;
    if (auto box = internal::fit_box(*hull, tolerance_m)) return box;
    return internal::fit_cylinder(*hull, tolerance_m);
}

/// The vertices of the convex hull of `points`, less those it can lose
/// while moving its surface by at most `tolerance_m`: greedily, the vertex
/// nearest the hull of the others goes while every vertex dropped so far
/// stays within the tolerance of the smaller hull (which lies inside the
/// original, so that bounds the change both ways). At least 4 remain.
[[nodiscard]] inline std::vector<Vector3> simplified_hull(const std::vector<Vector3>& points, double tolerance_m) {
    const auto hull = internal::convex_hull(points);
    if (!hull) return points;
    std::vector<Vector3> kept = hull->vertices, dropped;
    if (!(tolerance_m > 0.0)) return kept;
    // A point inside the smaller hull is at distance 0 from the solid.
    auto inside = [](const internal::Hull& h, const Vector3& p) {
        for (int f = 0; f < h.topology.faces.size(); ++f) {
            const std::vector<int> v = internal::face_vertices(h, f);
            const Vector3 a = internal::vertex(h, v[0]);
            const Vector3 n = (internal::vertex(h, v[1]) - a).cross(internal::vertex(h, v[2]) - a);
            if (n.dot(p - a) > 0.0) return false;
        }
        return true;
    };
    auto deviation = [&](const std::vector<Vector3>& candidate, const std::vector<Vector3>& gone) {
        const auto smaller = internal::convex_hull(candidate);
        if (!smaller) return 1e300;
        double worst = 0.0;
        for (const Vector3& p : gone)
            if (!inside(*smaller, p)) worst = std::max(worst, internal::distance_to_surface(*smaller, p));
        return worst;
    };
    while (kept.size() > 4) {
        std::size_t best = kept.size();
        double best_deviation = tolerance_m;
        for (std::size_t i = 0; i < kept.size(); ++i) {
            std::vector<Vector3> candidate = kept, gone = dropped;
            gone.push_back(candidate[i]);
            candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(i));
            if (const double d = deviation(candidate, gone); d <= best_deviation) {
                best = i;
                best_deviation = d;
            }
        }
        if (best == kept.size()) break;
        dropped.push_back(kept[best]);
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(best));
    }
    return kept;
}

/// Refuses, naming `field`, a mesh that is not a usable closed surface:
/// a non-finite pose or vertex, an index out of range, a triangle of no area,
/// an edge not shared by exactly two triangles wound opposite ways (after
/// vertices at the same position are taken as one), or no enclosed volume
/// (inward winding).
inline void check_triangle_mesh(const TriangleMesh& mesh, const std::string& field) {
    require_finite_entries(field + ".pose.position", mesh.pose.position);
    require_finite_entries(field + ".pose.orientation", mesh.pose.orientation.coeffs());
    if (mesh.vertices.size() < 4)
        detail::refuse(field + ".vertices", std::to_string(mesh.vertices.size()) + " points", "must be at least 4");
    if (mesh.triangles.size() < 4)
        detail::refuse(field + ".triangles", std::to_string(mesh.triangles.size()) + " triangles",
                       "must be at least 4 to close a volume");
    Vector3 lo = Vector3::Constant(1e300), hi = Vector3::Constant(-1e300);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        require_finite_entries(field + ".vertices[" + std::to_string(i) + "]", mesh.vertices[i]);
        lo = lo.cwiseMin(mesh.vertices[i]);
        hi = hi.cwiseMax(mesh.vertices[i]);
    }
    const double size = (hi - lo).norm();
    // One index per distinct position: meshes from STL files repeat a
    // vertex for each triangle that uses it.
    std::map<std::array<double, 3>, int> first_at;
    std::vector<int> welded(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vector3& v = mesh.vertices[i];
        welded[i] = first_at.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(i)).first->second;
    }
    std::vector<std::array<int, 3>> welded_triangles;
    welded_triangles.reserve(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const std::string name = field + ".triangles[" + std::to_string(t) + "]";
        for (const int i : mesh.triangles[t])
            if (i < 0 || static_cast<std::size_t>(i) >= mesh.vertices.size())
                detail::refuse(name, std::to_string(i),
                               "is not an index of the " + std::to_string(mesh.vertices.size()) + " vertices");
        const auto& [a, b, c] = mesh.triangles[t];
        const Vector3 normal = (mesh.vertices[static_cast<std::size_t>(b)] - mesh.vertices[static_cast<std::size_t>(a)])
                                   .cross(mesh.vertices[static_cast<std::size_t>(c)] -
                                          mesh.vertices[static_cast<std::size_t>(a)]);
        if (!(normal.norm() > 1e-12 * size * size))
            detail::refuse(name,
                           "(" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) + ")",
                           "has no area: its vertices are (nearly) on a line");
        welded_triangles.push_back({welded[static_cast<std::size_t>(a)], welded[static_cast<std::size_t>(b)],
                                    welded[static_cast<std::size_t>(c)]});
    }
    if (const EdgePairing pairing = edge_pairing(welded_triangles); !pairing.closed())
        detail::refuse(field + ".triangles",
                       "edge (" + std::to_string(pairing.first->first) + ", " + std::to_string(pairing.first->second) + ")",
                       "must be shared by exactly two triangles wound opposite ways: the mesh is not a closed, "
                       "consistently wound surface");
    if (!(enclosed_volume(mesh) > 0.0))
        detail::refuse(field + ".triangles", detail::describe(enclosed_volume(mesh)) + " m^3 enclosed",
                       "must enclose a volume: triangles are wound counter-clockwise seen from outside");
}

namespace internal {

/// The contact-added callback: Bullet's internal-edge correction for
/// contacts on a triangle of a mesh that carries edge information. Bullet
/// calls it only for bodies flagged CF_CUSTOM_MATERIAL_CALLBACK (the
/// environment's meshes), so other scenes never reach it; it reads only
/// the contact and the mesh's own information, so worlds on several threads
/// may share it. The mesh is always the manifold's second body (Bullet's
/// convex-concave pairs put the triangle as B).
inline bool adjust_internal_edges(btManifoldPoint& point, const btCollisionObjectWrapper* a, int, int,
                                  const btCollisionObjectWrapper* b, int part_b, int index_b) {
    btAdjustInternalEdgeContacts(point, b, a, part_b, index_b);
    return false;
}

/// `gContactAddedCallback` is one global pointer for the process: set once
/// (thread-safe static initialisation), and refused if something else owns it.
inline void install_internal_edge_callback() {
    static std::once_flag once;
    std::call_once(once, [] {
        if (gContactAddedCallback == nullptr) gContactAddedCallback = &adjust_internal_edges;
    });
    if (gContactAddedCallback != &adjust_internal_edges)
        detail::refuse("scene.environment_meshes", "gContactAddedCallback already set",
                       "Bullet's contact-added callback belongs to another user in this program; triangle-mesh "
                       "environments need it for their internal-edge correction");
}

/// A static triangle mesh: Bullet's copy of the triangles, its BVH shape and
/// the edge information the contact callback reads.
struct TriangleMeshShape {
    std::unique_ptr<btTriangleMesh> triangles;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
    std::unique_ptr<btTriangleInfoMap> edges;

    /// Margin 0: a triangle's margin lies on both sides of it, so any other
    /// would move the surface out from where the mesh says (a hull is shrunk
    /// by its margin for the same reason; the pair still has the part's).
    explicit TriangleMeshShape(const TriangleMesh& mesh) {
        triangles = std::make_unique<btTriangleMesh>(true, false);
        for (const Vector3& v : mesh.vertices) (void)triangles->findOrAddVertex(btVector3(v.x(), v.y(), v.z()), false);
        for (const auto& t : mesh.triangles) triangles->addTriangleIndices(t[0], t[1], t[2]);
        shape = std::make_unique<btBvhTriangleMeshShape>(triangles.get(), true, true);
        shape->setMargin(0.0);
        Vector3 lo = Vector3::Constant(1e300), hi = Vector3::Constant(-1e300);
        for (const Vector3& v : mesh.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        const double size = (hi - lo).norm();
        // Bullet's thresholds are for metre-sized meshes (a 0.1 mm weld and
        // 0.01 mm² degenerate area would merge and drop a small part's
        // features): weld only coincident vertices, keep every triangle the
        // check accepted.
        edges = std::make_unique<btTriangleInfoMap>();
        edges->m_equalVertexThreshold = (1e-9 * size) * (1e-9 * size);
        edges->m_zeroAreaThreshold = (1e-12 * size * size) * (1e-12 * size * size);
        btGenerateInternalEdgeInfo(shape.get(), edges.get());
    }
};

}  // namespace internal

}  // namespace aobest::bullet
