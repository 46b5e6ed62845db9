#pragma once
// Vectors and poses between Eigen (aobest's) and Bullet's types.

#include "aobest/geometry/pose.hpp"

#include <LinearMath/btTransform.h>

namespace aobest::bullet::internal {

inline btVector3 to_bt(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
inline Vector3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btTransform to_bt(const Pose& p) {
    const auto& q = p.orientation;
    return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bt(p.position));
}

}  // namespace aobest::bullet::internal
