#pragma once
// Down-projections of SE(3) that planning may run on (paper, Sec. V): which of
// the six twist components [vx vy vz wx wy wz] are free. The same mask locks
// DoFs in the physics, restricts sampled controls and the grasp noise, and
// selects the axes of the cell-map key.

#include <array>
#include <string_view>

namespace aobest {

enum class DofProjection {
    planar3,  ///< x, z and rotation about y (the x-z plane).
    spatial5, ///< x, y, z and rotations about x and y; spin about the part's z axis locked.
    spatial6, ///< all six.
};

using AxisMask = std::array<bool, 6>;

[[nodiscard]] constexpr AxisMask free_axes(DofProjection dof) noexcept {
    switch (dof) {
        case DofProjection::planar3: return {true, false, true, false, true, false};
        case DofProjection::spatial5: return {true, true, true, true, true, false};
        case DofProjection::spatial6: break;
    }
    return {true, true, true, true, true, true};
}

[[nodiscard]] constexpr std::string_view to_string(DofProjection dof) noexcept {
    switch (dof) {
        case DofProjection::planar3: return "3d";
        case DofProjection::spatial5: return "5d";
        case DofProjection::spatial6: break;
    }
    return "6d";
}

}  // namespace aobest
