#include "aobest/geometry/box_gap.hpp"

#include <doctest/doctest.h>

#include <random>
#include <vector>

using namespace aobest;

namespace {

// Points on the surface of the box (rotation, center, half): a grid on each face.
std::vector<Vector3> surface_points(const Eigen::Matrix3d& rotation, const Vector3& center, const Vector3& half) {
    std::vector<Vector3> points;
    constexpr int n = 8;
    for (int axis = 0; axis < 3; ++axis)
        for (const double side : {-1.0, 1.0})
            for (int i = 0; i <= n; ++i)
                for (int j = 0; j <= n; ++j) {
                    Vector3 local;
                    local[axis] = side;
                    local[(axis + 1) % 3] = -1.0 + 2.0 * i / n;
                    local[(axis + 2) % 3] = -1.0 + 2.0 * j / n;
                    points.push_back(center + rotation * local.cwiseProduct(half));
                }
    return points;
}

}  // namespace

TEST_CASE("box gap: aligned boxes apart along one axis are that far apart") {
    const Vector3 half(0.005, 0.005, 0.02);
    const double gap = box_gap_lower_bound(Eigen::Matrix3d::Identity(), Vector3(0.0, 0.0, 0.03), half,
                                           Vector3(0.001, 0.0, -0.0), Vector3(0.05, 0.05, 0.007));
    CHECK(gap == doctest::Approx(0.03 - 0.02 - 0.007));
    // Turned about the plate's normal, the part is as far from the plate.
    const Eigen::Matrix3d turned = Eigen::AngleAxisd(0.7, Vector3::UnitZ()).toRotationMatrix();
    CHECK(box_gap_lower_bound(turned, Vector3(0.0, 0.0, 0.03), half, Vector3::Zero(), Vector3(0.05, 0.05, 0.007)) ==
          doctest::Approx(0.003));
}

TEST_CASE("box gap: overlapping boxes give no positive gap") {
    const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.3, Vector3(1.0, 2.0, 0.5).normalized()).toRotationMatrix();
    CHECK(box_gap_lower_bound(tilted, Vector3(0.01, 0.0, 0.0), Vector3(0.01, 0.01, 0.01), Vector3::Zero(),
                              Vector3(0.01, 0.01, 0.01)) <= 0.0);
}

TEST_CASE("box gap: never more than the distance between the boxes' surfaces") {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.002, 0.03);
    int apart = 0;
    for (int trial = 0; trial < 60; ++trial) {
        CAPTURE(trial);
        const Eigen::Matrix3d rotation =
            Eigen::AngleAxisd(3.0 * unit(random), Vector3(unit(random), unit(random), unit(random)).normalized())
                .toRotationMatrix();
        const Vector3 half(size(random), size(random), size(random)), aligned_half(size(random), size(random), size(random));
        const Vector3 center = 0.06 * Vector3(unit(random), unit(random), unit(random));
        const double bound = box_gap_lower_bound(rotation, center, half, Vector3::Zero(), aligned_half);
        double closest = 1e9;  // over sampled surface points: at least the true distance
        const auto a = surface_points(rotation, center, half);
        const auto b = surface_points(Eigen::Matrix3d::Identity(), Vector3::Zero(), aligned_half);
        for (const Vector3& p : a)
            for (const Vector3& q : b) closest = std::min(closest, (p - q).norm());
        CHECK(bound <= closest + 1e-12);
        apart += bound > 0.0 ? 1 : 0;
    }
    CHECK(apart > 20);  // the draw puts many pairs apart, so the check above bites
}
