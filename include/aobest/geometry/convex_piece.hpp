#pragma once
// ConvexPiece: one convex piece of a part or of the environment, as the
// points whose convex hull it is, in the piece's frame placed at `pose`.
// A concave CAD part enters as several pieces (io/mesh_pieces.hpp cuts it).

#include "aobest/geometry/pose.hpp"

#include <vector>

namespace aobest {

struct ConvexPiece {
    Pose pose;
    std::vector<Vector3> vertices;
};

}  // namespace aobest
