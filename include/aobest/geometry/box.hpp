#pragma once
// A box: the geometry primitive of scenes. `half_extents` (m) along the box's
// own axes, placed by `pose` (in the part's frame for the part, in the world
// for the environment).

#include "aobest/errors.hpp"
#include "aobest/geometry/pose.hpp"

#include <string>
#include <vector>

namespace aobest {

struct Box {
    Pose pose;
    Vector3 half_extents = Vector3::Zero();
};

/// Refuses a box with a non-finite pose or a half extent that is not > 0,
/// naming `field` (e.g. "scene.environment[2]").
inline void validate_box(const Box& box, const std::string& field) {
    require_finite_entries(field + ".pose.position", box.pose.position);
    require_finite_entries(field + ".pose.orientation", box.pose.orientation.coeffs());
    for (int a = 0; a < 3; ++a)
        require_positive(field + ".half_extents[" + std::to_string(a) + "]", box.half_extents[a]);
}

/// `validate_box` for each box, as `field[i]`.
inline void validate_boxes(const std::vector<Box>& boxes, const std::string& field) {
    for (std::size_t i = 0; i < boxes.size(); ++i) validate_box(boxes[i], field + "[" + std::to_string(i) + "]");
}

}  // namespace aobest
