#pragma once
// How deep two boxes overlap, by the separating-axis test: the least
// overlap of their projections on the 15 candidate axes (the faces of each,
// the cross products of their edges), 0 when some axis separates them. For
// boxes this is the exact minimum translation that parts them. It checks
// scenes without an engine, where an engine's own measure (vertices inside
// faces) can miss an overlap that holds no vertex, e.g. a peg wider than its
// hole whose corners sit on the hole's edges.

#include "aobest/geometry/box.hpp"
#include "aobest/geometry/pose.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace aobest {

/// The overlap depth (m) of box `a` and box `b`, both placed in one frame.
[[nodiscard]] inline double box_overlap_depth(const Box& a, const Box& b) {
    const Eigen::Matrix3d ra = a.pose.orientation.toRotationMatrix();
    const Eigen::Matrix3d rb = b.pose.orientation.toRotationMatrix();
    const Vector3 between = b.pose.position - a.pose.position;
    std::array<Vector3, 15> axes;
    std::size_t count = 0;
    for (int i = 0; i < 3; ++i) axes[count++] = ra.col(i);
    for (int i = 0; i < 3; ++i) axes[count++] = rb.col(i);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const Vector3 axis = ra.col(i).cross(rb.col(j));
            if (axis.norm() > 1e-9) axes[count++] = axis.normalized();  // parallel edges: a face axis covers it
        }
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < count; ++k) {
        const Vector3& axis = axes[k];
        const double reach = (ra.transpose() * axis).cwiseAbs().dot(a.half_extents) +
                             (rb.transpose() * axis).cwiseAbs().dot(b.half_extents);
        const double overlap = reach - std::abs(axis.dot(between));
        if (overlap <= 0.0) return 0.0;
        depth = std::min(depth, overlap);
    }
    return depth;
}

/// The deepest overlap of the part's boxes (in its frame), placed at `pose`,
/// with the environment's boxes.
[[nodiscard]] inline double part_overlap_depth(const std::vector<Box>& part, const Pose& pose,
                                               const std::vector<Box>& environment) {
    double deepest = 0.0;
    for (const Box& p : part) {
        const Box placed{compose(pose, p.pose), p.half_extents};
        for (const Box& e : environment) deepest = std::max(deepest, box_overlap_depth(placed, e));
    }
    return deepest;
}

}  // namespace aobest
