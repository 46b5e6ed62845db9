#pragma once
// ConvexPiece: one convex piece of a part or of the environment, as the
// points whose convex hull it is, in the piece's frame placed at `pose`.
// Concave CAD parts enter as several pieces (one per object of a
// decomposed mesh file, see backends/bullet/obj_mesh.hpp).

#include "aobest/geometry/pose.hpp"

#include <vector>

namespace aobest {

struct ConvexPiece {
    Pose pose;
    std::vector<Vector3> vertices;
};

}  // namespace aobest
