#pragma once
// A box: the geometry primitive of scenes. `half_extents` (m) along the box's
// own axes, placed by `pose` (in the part's frame for the part, in the world
// for the environment).

#include "aobest/geometry/pose.hpp"

namespace aobest {

struct Box {
    Pose pose;
    Vector3 half_extents = Vector3::Zero();
};

}  // namespace aobest
