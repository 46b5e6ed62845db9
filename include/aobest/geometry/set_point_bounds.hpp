#pragma once
// SetPointBounds: the bounded set-point space of the paper (Sec. III-B), a
// box of positions and a largest rotation from a reference orientation.
// The dynamics rejects a segment whose set point leaves it; the steering
// sampler draws its targets in it.

#include "aobest/errors.hpp"
#include "aobest/geometry/pose.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace aobest {

struct SetPointBounds {
    Vector3 min_position_m = Vector3::Constant(-std::numeric_limits<double>::infinity());
    Vector3 max_position_m = Vector3::Constant(std::numeric_limits<double>::infinity());
    Eigen::Quaterniond reference_orientation = Eigen::Quaterniond::Identity();
    double max_rotation_rad = std::numbers::pi;  ///< from the reference orientation, > 0

    void validate() const {
        for (int a = 0; a < 3; ++a) {
            const std::string axis = "[" + std::to_string(a) + "]";
            if (std::isnan(min_position_m[a])) detail::refuse("bounds.min_position_m" + axis, "nan", "is not a number");
            if (!(max_position_m[a] > min_position_m[a]))
                detail::refuse("bounds.max_position_m" + axis, detail::describe(max_position_m[a]),
                               "must exceed bounds.min_position_m" + axis + " = " + detail::describe(min_position_m[a]));
        }
        require_finite_entries("bounds.reference_orientation", reference_orientation.coeffs());
        require_positive("bounds.max_rotation_rad", max_rotation_rad);
    }

    [[nodiscard]] bool contains(const Pose& p) const {
        return (p.position.array() >= min_position_m.array()).all() &&
               (p.position.array() <= max_position_m.array()).all() &&
               rotation_log(p.orientation * reference_orientation.conjugate()).norm() <= max_rotation_rad;
    }

    /// True when every position axis has finite bounds (targets can be drawn).
    [[nodiscard]] bool finite() const {
        return min_position_m.allFinite() && max_position_m.allFinite();
    }
};

}  // namespace aobest
