// Convexity and the exact convex decomposition of closed meshes: a box is
// one piece, an L two, nothing fills the L's notch, and a block with a hole
// keeps its hole.
#include "aobest/geometry/convex_decomposition.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using namespace aobest;

namespace {

// A closed prism over the counter-clockwise `outline` (star-shaped from its
// first-vertex-free centre `c`), from z0 to z1.
TriangleMesh prism(const std::vector<Eigen::Vector2d>& outline, double z0, double z1, Eigen::Vector2d c) {
    TriangleMesh mesh;
    const int n = static_cast<int>(outline.size());
    for (const auto& p : outline) mesh.vertices.emplace_back(p.x(), p.y(), z0);
    for (const auto& p : outline) mesh.vertices.emplace_back(p.x(), p.y(), z1);
    mesh.vertices.emplace_back(c.x(), c.y(), z0);
    mesh.vertices.emplace_back(c.x(), c.y(), z1);
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        mesh.triangles.push_back({i, j, n + j});
        mesh.triangles.push_back({i, n + j, n + i});
        mesh.triangles.push_back({2 * n, j, i});
        mesh.triangles.push_back({2 * n + 1, n + i, n + j});
    }
    return mesh;
}

// The L of 20 x 20 mm with 10 mm arms, notch at x, y in [0, 10] mm.
TriangleMesh l_prism() {
    return prism({{-0.01, -0.01}, {0.01, -0.01}, {0.01, 0.0}, {0.0, 0.0}, {0.0, 0.01}, {-0.01, 0.01}}, -0.015, 0.015,
                 {-0.005, -0.005});
}

bool in_box_of(const std::vector<Vector3>& piece, const Vector3& p) {
    Eigen::AlignedBox3d box;
    for (const Vector3& v : piece) box.extend(v);
    return box.contains(p);
}

}  // namespace

TEST_CASE("a box is convex and one piece; its volume is its own") {
    const TriangleMesh box = prism({{-0.01, -0.02}, {0.01, -0.02}, {0.01, 0.02}, {-0.01, 0.02}}, 0.0, 0.05, {0.0, 0.0});
    CHECK(enclosed_volume(box) == doctest::Approx(0.02 * 0.04 * 0.05));
    CHECK(measure_concavity(box).depth_m < 1e-15);
    const ConvexDecomposition cut = decompose_convex(box);
    CHECK(cut.pieces.size() == 1);
    CHECK(std::abs(cut.volume_error()) < 1e-12);
}

TEST_CASE("an L is concave by its arm's width and cuts into two pieces that leave the notch empty") {
    const TriangleMesh l = l_prism();
    const Concavity concavity = measure_concavity(l);
    CHECK(concavity.depth_m == doctest::Approx(0.01));
    const ConvexDecomposition cut = decompose_convex(l);
    REQUIRE(cut.pieces.size() == 2);
    CHECK(cut.mesh_volume_m3 == doctest::Approx(3e-4 * 0.03));
    CHECK(std::abs(cut.volume_error()) < 1e-12);
    // Outside a piece's bounding box is outside the piece:
    // the notch's middle is in neither (a hull of the L would hold it).
    const Vector3 notch(0.005, 0.005, 0.0);
    for (const auto& piece : cut.pieces) CHECK_FALSE(in_box_of(piece, notch));
    const Vector3 arm(-0.005, 0.005, 0.0), bar(0.005, -0.005, 0.0);
    CHECK((in_box_of(cut.pieces[0], arm) || in_box_of(cut.pieces[1], arm)));
    CHECK((in_box_of(cut.pieces[0], bar) || in_box_of(cut.pieces[1], bar)));
}

TEST_CASE("a block with a round hole keeps its hole: the pieces' volume is the block's less the hole's") {
    // The block as the round hole's 32-gon wall, fanned out to a square rim,
    // built from a star-shaped outline whose inner ring is the hole: the
    // pieces must add up to the block minus the 32-gon prism.
    std::vector<Eigen::Vector2d> ring;
    const int n = 32;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        ring.emplace_back(0.005 * std::cos(a), 0.005 * std::sin(a));
    }
    const TriangleMesh cylinder = prism(ring, -0.02, 0.02, {0.0, 0.0});
    CHECK(measure_concavity(cylinder).depth_m < 1e-15);
    CHECK(decompose_convex(cylinder).pieces.size() == 1);
    // A tube: the cylinder's surface inside out, inside a box's.
    TriangleMesh tube = prism({{-0.01, -0.01}, {0.01, -0.01}, {0.01, 0.01}, {-0.01, 0.01}}, -0.02, 0.02, {0.0, 0.0});
    const int offset = static_cast<int>(tube.vertices.size());
    for (const Vector3& v : cylinder.vertices) tube.vertices.push_back(v);
    for (const auto& t : cylinder.triangles) tube.triangles.push_back({offset + t[0], offset + t[2], offset + t[1]});
    // Not one surface, but it encloses the box less the hole, which is what the cut must find.
    const ConvexDecomposition cut = decompose_convex(tube);
    const double expected = 0.02 * 0.02 * 0.04 - enclosed_volume(cylinder);
    CHECK(cut.mesh_volume_m3 == doctest::Approx(expected));
    CHECK(std::abs(cut.volume_error()) < 1e-9);
    CHECK(cut.pieces.size() > 4);
    for (const auto& piece : cut.pieces) CHECK(piece.size() >= 4);
}
