#include "aobest/geometry/pose.hpp"

#include <doctest/doctest.h>

#include <numbers>

using namespace aobest;

TEST_CASE("compose and inverse are consistent") {
    const Pose a{Vector3(0.1, -0.2, 0.3), rotation_exp(Vector3(0.3, -0.1, 0.2))};
    const Pose b{Vector3(-0.05, 0.02, 0.4), rotation_exp(Vector3(-0.2, 0.5, 0.1))};
    const Pose identity = compose(a, inverse(a));
    CHECK(identity.position.norm() == doctest::Approx(0.0).epsilon(1e-15).scale(1.0));
    CHECK(rotation_log(identity.orientation).norm() < 1e-12);
    const Pose ab = compose(a, b);
    const Pose back = compose(inverse(a), ab);
    CHECK((back.position - b.position).norm() < 1e-12);
    CHECK(pose_distance(back, b, 1.0) < 1e-12);
}

TEST_CASE("rotation log and exp are inverse, including small and near-pi angles") {
    const Vector3 cases[] = {Vector3(0.0, 0.0, 0.0), Vector3(1e-14, -2e-14, 0.0), Vector3(0.3, -0.2, 0.1),
                             Vector3(0.0, 3.1, 0.0), Vector3(-1.0, 1.0, 2.0).normalized() * 3.0};
    for (const Vector3& r : cases) {
        CHECK((rotation_log(rotation_exp(r)) - r).norm() < 1e-12);
    }
}

TEST_CASE("rotation about y matches the rotation vector (0, angle, 0)") {
    const double angle = 0.37;
    CHECK((rotation_log(rotation_about_y(angle)) - Vector3(0.0, angle, 0.0)).norm() < 1e-15);
    // Body x maps to (cos, 0, -sin): the x-z plane convention of the planar backend.
    const Vector3 x = rotation_about_y(angle) * Vector3::UnitX();
    CHECK(x.x() == doctest::Approx(std::cos(angle)));
    CHECK(x.z() == doctest::Approx(-std::sin(angle)));
}

TEST_CASE("pose distance weighs rotation by the rotation length") {
    const Pose a;
    const Pose b{Vector3(0.003, 0.0, 0.004), rotation_about_y(0.1)};
    CHECK(pose_distance(a, b, 0.0) == doctest::Approx(0.005));
    CHECK(pose_distance(a, b, 0.05) == doctest::Approx(std::sqrt(0.005 * 0.005 + 0.005 * 0.005)));
}
