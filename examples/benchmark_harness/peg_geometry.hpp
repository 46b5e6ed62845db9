#pragma once
// Peg-in-hole geometry built in code, for the benchmark's mesh rows and the
// Bullet backend's mesh tests: a prismatic peg (a polygon of `sides`, 4 for
// the square peg, 32 for the round one) and a block with a blind polygonal
// hole, as one closed triangle mesh or as convex pieces (a wedge per side of
// the hole and the floor). Same outer block as Peg-3D's boxes: 120 × 120 mm,
// top at z = 0, hole 25 mm deep, floor 10 mm thick. And a floor slab meshed
// as a grid, to slide across internal edges.

#include <aobest/geometry/convex_piece.hpp>
#include <aobest/geometry/triangle_mesh.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace aobest::bench {

struct HoleBlock {
    int sides = 32;                   ///< of the hole's polygon, a multiple of 4
    double hole_radius_m = 0.00525;   ///< its vertices lie on this circle
    double half_width_m = 0.06;       ///< of the square block
    double hole_depth_m = 0.025;
    double floor_m = 0.01;            ///< below the hole
};

/// The hole's polygon vertex i at height z: from 45°, so that with a
/// multiple of 4 sides the block's corners lie on rays through vertices and
/// each wedge is convex.
inline Vector3 hole_vertex(const HoleBlock& b, int i, double radius, double z) {
    const double angle = std::numbers::pi / 4 + 2 * std::numbers::pi * i / b.sides;
    return {radius * std::cos(angle), radius * std::sin(angle), z};
}

/// Where the ray through hole vertex i meets the block's side, at height z.
inline Vector3 block_vertex(const HoleBlock& b, int i, double z) {
    const Vector3 d = hole_vertex(b, i, 1.0, 0.0);
    const double to_side = b.half_width_m / std::max(std::abs(d.x()), std::abs(d.y()));
    return {to_side * d.x(), to_side * d.y(), z};
}

/// The block as one closed, outward-wound mesh.
inline TriangleMesh hole_block_mesh(const HoleBlock& b) {
    const int n = b.sides;
    const double bottom = -b.hole_depth_m - b.floor_m;
    TriangleMesh mesh;
    // Rings of n vertices: hole top, hole bottom, block top, block bottom;
    // then the centres of the hole's floor and of the block's bottom.
    for (int i = 0; i < n; ++i) mesh.vertices.push_back(hole_vertex(b, i, b.hole_radius_m, 0.0));
    for (int i = 0; i < n; ++i) mesh.vertices.push_back(hole_vertex(b, i, b.hole_radius_m, -b.hole_depth_m));
    for (int i = 0; i < n; ++i) mesh.vertices.push_back(block_vertex(b, i, 0.0));
    for (int i = 0; i < n; ++i) mesh.vertices.push_back(block_vertex(b, i, bottom));
    mesh.vertices.push_back(Vector3(0, 0, -b.hole_depth_m));
    mesh.vertices.push_back(Vector3(0, 0, bottom));
    const int hole_floor = 4 * n, block_bottom = 4 * n + 1;
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        const int p = i, pj = j, pd = n + i, pdj = n + j, q = 2 * n + i, qj = 2 * n + j, d = 3 * n + i,
                  dj = 3 * n + j;
        mesh.triangles.push_back({p, q, qj});  // top face, up
        mesh.triangles.push_back({p, qj, pj});
        mesh.triangles.push_back({p, pj, pd});  // hole wall, towards the axis
        mesh.triangles.push_back({pj, pdj, pd});
        mesh.triangles.push_back({hole_floor, pd, pdj});  // hole floor, up
        mesh.triangles.push_back({q, d, dj});  // block side, out
        mesh.triangles.push_back({q, dj, qj});
        mesh.triangles.push_back({block_bottom, dj, d});  // bottom, down
    }
    return mesh;
}

/// The same block as convex pieces: one wedge per side of the hole, from the
/// hole to the block's side, and the floor under them.
inline std::vector<ConvexPiece> hole_block_pieces(const HoleBlock& b) {
    std::vector<ConvexPiece> pieces;
    for (int i = 0; i < b.sides; ++i) {
        ConvexPiece wedge;
        for (const double z : {0.0, -b.hole_depth_m})
            for (const int k : {i, (i + 1) % b.sides}) {
                wedge.vertices.push_back(hole_vertex(b, k, b.hole_radius_m, z));
                wedge.vertices.push_back(block_vertex(b, k, z));
            }
        pieces.push_back(std::move(wedge));
    }
    ConvexPiece floor;
    for (const double z : {-b.hole_depth_m, -b.hole_depth_m - b.floor_m})
        for (const double x : {-b.half_width_m, b.half_width_m})
            for (const double y : {-b.half_width_m, b.half_width_m}) floor.vertices.push_back(Vector3(x, y, z));
    pieces.push_back(std::move(floor));
    return pieces;
}

/// A prism along z centred at the origin: a regular polygon of `sides` on
/// the circle of `radius_m`, `half_length_m` either side (4 sides from 45°
/// make a square peg, 32 a round one).
inline ConvexPiece prism_peg(int sides, double radius_m, double half_length_m) {
    ConvexPiece peg;
    for (const double z : {-half_length_m, half_length_m})
        for (int i = 0; i < sides; ++i) {
            const double angle = std::numbers::pi / 4 + 2 * std::numbers::pi * i / sides;
            peg.vertices.push_back(Vector3(radius_m * std::cos(angle), radius_m * std::sin(angle), z));
        }
    return peg;
}

// A slab whose top is z = 0, each face a grid of `cells` × `cells` squares
// (two triangles each): the internal edges a sliding part crosses.
inline TriangleMesh gridded_slab(double half_width, double thickness, int cells) {
    TriangleMesh mesh;
    const Vector3 lo(-half_width, -half_width, -thickness), hi(half_width, half_width, 0.0);
    // Each face: a fixed axis at its low or high side, two running axes in
    // the order that winds it outward.
    for (int axis = 0; axis < 3; ++axis)
        for (const bool high : {false, true}) {
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            if (!high) std::swap(u, v);
            const int base = static_cast<int>(mesh.vertices.size());
            for (int i = 0; i <= cells; ++i)
                for (int j = 0; j <= cells; ++j) {
                    Vector3 p;
                    p[axis] = high ? hi[axis] : lo[axis];
                    p[u] = lo[u] + (hi[u] - lo[u]) * i / cells;
                    p[v] = lo[v] + (hi[v] - lo[v]) * j / cells;
                    mesh.vertices.push_back(p);
                }
            auto at = [&](int i, int j) { return base + i * (cells + 1) + j; };
            for (int i = 0; i < cells; ++i)
                for (int j = 0; j < cells; ++j) {
                    mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                    mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
                }
        }
    return mesh;
}

}  // namespace aobest::bench
