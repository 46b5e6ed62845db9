#pragma once
// A lower bound on the distance between an oriented box and an axis-aligned
// one: the widest gap between their projections on the six face axes. Any
// unit axis gives a lower bound (projection does not lengthen a segment);
// the edge-edge axes of the full separating-axis test would tighten it by
// little and cost more. Negative or zero when no face axis separates them
// (they may still be apart). The Bullet backend culls far contact pairs with
// it: a bound, never an estimate, so a culled pair is one that is apart.

#include "aobest/geometry/pose.hpp"

#include <algorithm>

namespace aobest {

/// The box at `center` with `half` extents along the columns of `rotation`,
/// and the world-aligned box at `aligned_center` with `aligned_half`: a
/// distance no greater than theirs (m).
[[nodiscard]] inline double box_gap_lower_bound(const Eigen::Matrix3d& rotation, const Vector3& center,
                                                const Vector3& half, const Vector3& aligned_center,
                                                const Vector3& aligned_half) {
    const Vector3 between = center - aligned_center;
    const Eigen::Matrix3d reach = rotation.cwiseAbs();
    // World axes: the oriented box reaches |R| e along them; its own axes:
    // the aligned box reaches |R|ᵀ b along them.
    const Vector3 world_gaps = between.cwiseAbs() - aligned_half - reach * half;
    const Vector3 own_gaps = (rotation.transpose() * between).cwiseAbs() - half - reach.transpose() * aligned_half;
    return std::max(world_gaps.maxCoeff(), own_gaps.maxCoeff());
}

}  // namespace aobest
