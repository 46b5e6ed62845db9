#pragma once
// Whitney's quasi-static peg-in-hole, in the plane: what the known-answer
// suite holds every engine to (D. E. Whitney, "Quasi-static assembly of
// compliantly supported rigid parts", ASME J. Dyn. Sys., Meas., Control 104,
// 1982, pp. 65-77).
//
// A rigid peg of half width r and half length a, its frame at its centre,
// in a slot of half width R whose top face is z = 0 and walls x = ±R.
// Tilted by φ about y (its top towards +x), the peg is in two-point contact
// when its lower left corner lies on the left wall and its right face passes
// through the slot's right edge (R, 0); the insertion depth l is the
// distance along the peg from its bottom face to that edge, l ≈ (D − d)/φ
// for small φ (D = 2R, d = 2r: Whitney's two-point geometry).
//
// Quasi-static and rigid, the peg stays still under a load (a force F at its
// centre and a torque τ about y) exactly when contact forces inside the two
// Coulomb cones balance it: −(F, τ) lies in the cone spanned by the four
// edge wrenches n_i ± μ t_i of the two contacts. Whitney's two results are
// statements about that cone:
//  - wedging: with no load at all the two contacts can squeeze the peg in
//    equilibrium (the cone holds a line) iff l < μ d, to first order in φ;
//  - jamming: for l > μ d the loads that hold the peg, at a given force,
//    are the torques outside an interval; for small φ its two-point end is
//    Whitney's line M/(r F_z) = −λ − μ (F_x/F_z)(1 + λ), λ = l/(μ d), with
//    M the torque about the peg's tip that tilts it back (the sign here:
//    τ_y > 0 tilts the top towards +x).
// `held_torques` computes the interval exactly (every pair of edge wrenches
// that balances the force), so the tests need no small-angle formula; the
// formula checks the computation (tests/unit/known_answer/whitney.cpp).

#include "aobest/geometry/pose.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace aobest::known_answer {

using Vector2 = Eigen::Vector2d;  // (x, z)

/// The y component of r × f for r, f in the x-z plane: positive turns +z
/// towards +x, as a rotation about +y does.
inline double moment_y(const Vector2& r, const Vector2& f) { return r.y() * f.x() - r.x() * f.y(); }

struct PegInSlot {
    double peg_half_width_m = 0.005;     ///< r
    double peg_half_length_m = 0.025;    ///< a
    double slot_half_width_m = 0.00525;  ///< R > r
};

/// The peg in two-point contact at tilt φ > 0.
struct TwoPointContact {
    double tilt_rad = 0.0;
    Vector2 centre = Vector2::Zero();       ///< the peg's frame, (x, z)
    Vector2 wall_point = Vector2::Zero();   ///< its lower left corner, on the wall x = -R
    Vector2 edge_point = Vector2::Zero();   ///< the slot's edge (R, 0), on its right face
    double insertion_depth_m = 0.0;         ///< l, along the peg from its bottom face to the edge
};

[[nodiscard]] inline TwoPointContact two_point_contact(const PegInSlot& g, double tilt_rad) {
    const double r = g.peg_half_width_m, R = g.slot_half_width_m;
    const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
    const Vector2 axis(s, c), right(c, -s);
    // Bottom-face centre B: the corner B - r·right on x = -R, and
    // (edge - B)·right = r.
    const double bx = r * c - R;
    const double bz = (r - (R - bx) * c) / s;
    const Vector2 bottom(bx, bz);
    TwoPointContact t;
    t.tilt_rad = tilt_rad;
    t.centre = bottom + g.peg_half_length_m * axis;
    t.wall_point = bottom - r * right;
    t.edge_point = Vector2(R, 0.0);
    t.insertion_depth_m = (t.edge_point - bottom).dot(axis);
    return t;
}

/// The tilt at which two-point contact is at insertion depth `depth_m`.
/// The depth (D − d cos φ)/sin φ falls with the tilt down to √(D² − d²) at
/// cos φ = d/D (the peg across the slot's diagonal); shallower two-point
/// contact does not exist, and is refused. Bisection to 1e-12 rad.
[[nodiscard]] inline TwoPointContact two_point_contact_at_depth(const PegInSlot& g, double depth_m) {
    double lo = 1e-6, hi = std::acos(g.peg_half_width_m / g.slot_half_width_m);
    if (!(depth_m > two_point_contact(g, hi).insertion_depth_m))
        throw std::invalid_argument("no two-point contact is as shallow as " + std::to_string(depth_m) + " m");
    for (int k = 0; k < 200 && hi - lo > 1e-12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (two_point_contact(g, mid).insertion_depth_m > depth_m ? lo : hi) = mid;
    }
    return two_point_contact(g, 0.5 * (lo + hi));
}

/// A contact wrench on the peg about its centre: force (x, z), torque y.
using PlanarWrench = Eigen::Vector3d;

/// The four edges of the two friction cones, as wrenches on the peg: the
/// wall pushes +x with friction along z; the edge pushes along the peg
/// face's inward normal with friction along its axis.
[[nodiscard]] inline std::array<PlanarWrench, 4> cone_edges(const TwoPointContact& t, double friction) {
    const double c = std::cos(t.tilt_rad), s = std::sin(t.tilt_rad);
    const Vector2 axis(s, c), inward(-c, s);
    std::array<PlanarWrench, 4> edges;
    int k = 0;
    for (const auto& [point, normal, tangent] :
         {std::tuple{t.wall_point, Vector2(1.0, 0.0), Vector2(0.0, 1.0)}, std::tuple{t.edge_point, inward, axis}})
        for (const double sign : {1.0, -1.0}) {
            const Vector2 f = normal + sign * friction * tangent;
            edges[static_cast<std::size_t>(k++)] = PlanarWrench(f.x(), f.y(), moment_y(point - t.centre, f));
        }
    return edges;
}

/// The torques about the centre, at force `force_N` on the peg, that contact
/// forces balance: [lo, hi] (either end may be infinite), or none. A load
/// (force_N, τ) holds the peg still iff τ is in it.
struct TorqueInterval {
    double lo = 0.0, hi = 0.0;
    [[nodiscard]] bool holds(double torque_Nm) const { return lo <= torque_Nm && torque_Nm <= hi; }
    /// How far τ lies from the interval's nearer end (> 0 inside, < 0 outside).
    [[nodiscard]] double margin(double torque_Nm) const { return std::min(torque_Nm - lo, hi - torque_Nm); }
};

[[nodiscard]] inline std::optional<TorqueInterval> held_torques(const TwoPointContact& t, double friction,
                                                                const Vector2& force_N) {
    // −(F, τ) = Σ w_j g_j with w ≥ 0. The weights that balance the force
    // form a polyhedron: its vertices use two edges (the force rows fix
    // them), its unbounded directions three (a weighting with no force, one
    // of the two rows' cross product); a direction whose torque does not
    // vanish opens that end of the interval.
    const auto g = cone_edges(t, friction);
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo = inf, hi = -inf;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i + 1; j < 4; ++j) {
            Eigen::Matrix2d A;
            A << g[i].head<2>(), g[j].head<2>();
            if (std::abs(A.determinant()) <= 1e-12 * A.squaredNorm()) continue;
            const Vector2 w = A.inverse() * (-force_N);
            if (w.minCoeff() < -1e-12) continue;
            const double torque = -(w[0] * g[i][2] + w[1] * g[j][2]);
            lo = std::min(lo, torque);
            hi = std::max(hi, torque);
        }
    if (lo > hi) return std::nullopt;
    for (std::size_t skip = 0; skip < 4; ++skip) {
        std::array<std::size_t, 3> k{};
        for (std::size_t i = 0, n = 0; i < 4; ++i)
            if (i != skip) k[n++] = i;
        const Eigen::Vector3d fx(g[k[0]][0], g[k[1]][0], g[k[2]][0]), fz(g[k[0]][1], g[k[1]][1], g[k[2]][1]);
        Eigen::Vector3d w = fx.cross(fz);
        if (w.maxCoeff() <= 0.0) w = -w;
        if (!(w.minCoeff() >= 0.0) || w.norm() < 1e-12) continue;
        const double torque = -(w[0] * g[k[0]][2] + w[1] * g[k[1]][2] + w[2] * g[k[2]][2]);
        if (torque > 1e-12 * w.norm()) hi = inf;
        if (torque < -1e-12 * w.norm()) lo = -inf;
    }
    return TorqueInterval{lo, hi};
}

/// Whether the two contacts can squeeze the peg with no load (Whitney's
/// wedging): contact forces in the two cones, not all zero, balance each
/// other, so that torques of both signs are held with no force.
[[nodiscard]] inline bool wedges(const TwoPointContact& t, double friction) {
    const auto interval = held_torques(t, friction, Vector2::Zero());
    return interval && interval->lo < 0.0 && interval->hi > 0.0;
}

}  // namespace aobest::known_answer
