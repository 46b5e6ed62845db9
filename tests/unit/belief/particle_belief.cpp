#include "aobest/belief/grasp_noise.hpp"
#include "aobest/belief/particle_belief.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace aobest;

TEST_CASE("the projection is the mean pose of the alive particles") {
    ParticleBelief b;
    Particle p;
    p.pose = {Vector3(0.01, 0.0, 0.0), rotation_about_y(0.1)};
    b.particles.push_back(p);
    p.pose = {Vector3(0.03, 0.0, 0.02), rotation_about_y(0.3)};
    b.particles.push_back(p);
    p.pose = {Vector3(9.0, 9.0, 9.0), rotation_about_y(1.0)};
    p.alive = false;  // removed particles do not count
    b.particles.push_back(p);
    const auto x = b.projection();
    CHECK(x[0] == doctest::Approx(0.02));
    CHECK(x[2] == doctest::Approx(0.01));
    CHECK(x[4] == doctest::Approx(0.2));  // rotations about one axis average exactly
    CHECK(b.alive_count() == 2);
    CHECK(b.particle_count() == 3);
    // The spread: RMS distance of the alive positions from their mean.
    CHECK(b.spread() == doctest::Approx(std::sqrt(0.01 * 0.01 + 0.01 * 0.01)));
    ParticleBelief one;
    one.particles.push_back(b.particles[0]);
    CHECK(one.spread() == 0.0);
}

TEST_CASE("start particles carry Gaussian grasp errors of the given sigma on the free axes only") {
    GraspNoise noise{.translation_sigma_m = 0.0025, .rotation_sigma_rad = 0.015};
    const Pose start{Vector3(0.0, 0.0, 0.1), Eigen::Quaterniond::Identity()};
    Rng rng(9);
    const ParticleBelief b = sample_start_belief(start, noise, DofProjection::planar3, 20000, rng);
    double sx = 0, sz = 0, sr = 0, y = 0;
    for (const auto& p : b.particles) {
        const Vector3 r = rotation_log(p.grasp_error.orientation);
        sx += p.grasp_error.position.x() * p.grasp_error.position.x();
        sz += p.grasp_error.position.z() * p.grasp_error.position.z();
        sr += r.y() * r.y();
        y += std::abs(p.grasp_error.position.y()) + std::abs(r.x()) + std::abs(r.z());
        // Each particle starts with its controlled frame on the set point.
        REQUIRE(pose_distance(controlled_frame(p), start, 1.0) < 1e-12);
        REQUIRE(p.twist.isZero(0.0));
    }
    const double n = static_cast<double>(b.particle_count());
    CHECK(std::sqrt(sx / n) == doctest::Approx(0.0025).epsilon(0.03));
    CHECK(std::sqrt(sz / n) == doctest::Approx(0.0025).epsilon(0.03));
    CHECK(std::sqrt(sr / n) == doctest::Approx(0.015).epsilon(0.03));
    CHECK(y == 0.0);
}

TEST_CASE("the nominal belief of standard EST is one particle with the nominal grasp") {
    const Pose start{Vector3(0.0, 0.0, 0.1), Eigen::Quaterniond::Identity()};
    const ParticleBelief b = nominal_start_belief(start);
    REQUIRE(b.particle_count() == 1);
    CHECK(pose_distance(b.particles[0].grasp_error, Pose{}, 1.0) == 0.0);
    CHECK(pose_distance(b.particles[0].pose, start, 1.0) == 0.0);
}

TEST_CASE("bitwise equality sees a one-ulp difference") {
    const Pose start{Vector3(0.0, 0.0, 0.1), Eigen::Quaterniond::Identity()};
    Rng rng(1);
    const ParticleBelief a = sample_start_belief(start, GraspNoise{}, DofProjection::spatial6, 5, rng);
    ParticleBelief b = a;
    CHECK(bitwise_equal(a, b));
    b.particles[3].twist[4] = std::nextafter(0.0, 1.0);
    CHECK_FALSE(bitwise_equal(a, b));
}

TEST_CASE("a stratified belief puts exactly one particle in each of the N equiprobable strata of every free axis") {
    const GraspNoise noise{.translation_sigma_m = 0.0025, .rotation_sigma_rad = 0.015};
    const Pose start{Vector3(0.0, 0.0, 0.1), Eigen::Quaterniond::Identity()};
    for (const std::size_t n : {1U, 7U, 10U}) {
        CAPTURE(n);
        Rng rng(n);
        const ParticleBelief b =
            sample_start_belief(start, noise, DofProjection::spatial5, n, rng, BeliefSampling::stratified);
        REQUIRE(b.particle_count() == n);
        // Axes 0-2 translate; 3 and 4 rotate about x and y; the peg spin (z) is locked in 5 DoF.
        for (int axis = 0; axis < 5; ++axis) {
            CAPTURE(axis);
            std::vector<int> hits(n, 0);
            for (const auto& p : b.particles) {
                const double value = axis < 3 ? p.grasp_error.position[axis] / noise.translation_sigma_m
                                              : rotation_log(p.grasp_error.orientation)[axis - 3] / noise.rotation_sigma_rad;
                const double cdf = 0.5 * std::erfc(-value / std::sqrt(2.0));
                ++hits[std::min(n - 1, static_cast<std::size_t>(cdf * static_cast<double>(n)))];
                REQUIRE(pose_distance(controlled_frame(p), start, 1.0) < 1e-12);
            }
            for (const int h : hits) CHECK(h == 1);
        }
        for (const auto& p : b.particles) CHECK(rotation_log(p.grasp_error.orientation).z() == 0.0);
    }
}

TEST_CASE("stratified draws are still draws of the noise: the spread over many beliefs matches sigma") {
    const GraspNoise noise{.translation_sigma_m = 0.0025, .rotation_sigma_rad = 0.015};
    Rng rng(4);
    double sx = 0.0, sr = 0.0;
    std::size_t count = 0;
    for (int k = 0; k < 2000; ++k) {
        const ParticleBelief b =
            sample_start_belief(Pose{}, noise, DofProjection::planar3, 10, rng, BeliefSampling::stratified);
        for (const auto& p : b.particles) {
            sx += p.grasp_error.position.x() * p.grasp_error.position.x();
            sr += rotation_log(p.grasp_error.orientation).y() * rotation_log(p.grasp_error.orientation).y();
            ++count;
        }
    }
    CHECK(std::sqrt(sx / static_cast<double>(count)) == doctest::Approx(0.0025).epsilon(0.02));
    CHECK(std::sqrt(sr / static_cast<double>(count)) == doctest::Approx(0.015).epsilon(0.02));
}
