#include "aobest/assembly/contact_spread.hpp"
#include "aobest/assembly/grasp_noise.hpp"
#include "aobest/assembly/particle_belief.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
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
    for (std::size_t i = 0; i < b.particle_count(); ++i) {
        const Pose& e = b.grasp_error(i);
        const Vector3 r = rotation_log(e.orientation);
        sx += e.position.x() * e.position.x();
        sz += e.position.z() * e.position.z();
        sr += r.y() * r.y();
        y += std::abs(e.position.y()) + std::abs(r.x()) + std::abs(r.z());
        // Each particle starts with its controlled frame on the set point.
        REQUIRE(pose_distance(b.controlled_frame(i), start, 1.0) < 1e-12);
        REQUIRE(b.particles[i].twist.isZero(0.0));
        REQUIRE(b.traits_of(i).material.nominal());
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
    CHECK(pose_distance(b.grasp_error(0), Pose{}, 1.0) == 0.0);
    CHECK(b.traits_of(0).material.nominal());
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
            for (std::size_t i = 0; i < n; ++i) {
                const Pose& e = b.grasp_error(i);
                const double value = axis < 3 ? e.position[axis] / noise.translation_sigma_m
                                              : rotation_log(e.orientation)[axis - 3] / noise.rotation_sigma_rad;
                const double cdf = 0.5 * std::erfc(-value / std::sqrt(2.0));
                ++hits[std::min(n - 1, static_cast<std::size_t>(cdf * static_cast<double>(n)))];
                REQUIRE(pose_distance(b.controlled_frame(i), start, 1.0) < 1e-12);
            }
            for (const int h : hits) CHECK(h == 1);
        }
        for (std::size_t i = 0; i < n; ++i) CHECK(rotation_log(b.grasp_error(i).orientation).z() == 0.0);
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
        for (std::size_t i = 0; i < b.particle_count(); ++i) {
            const Pose& e = b.grasp_error(i);
            sx += e.position.x() * e.position.x();
            sr += rotation_log(e.orientation).y() * rotation_log(e.orientation).y();
            ++count;
        }
    }
    CHECK(std::sqrt(sx / static_cast<double>(count)) == doctest::Approx(0.0025).epsilon(0.02));
    CHECK(std::sqrt(sr / static_cast<double>(count)) == doctest::Approx(0.015).epsilon(0.02));
}

TEST_CASE("a polar belief stratifies the radius of the lateral and tilt pairs, turns each stratum a golden angle on, and "
          "stratifies the rest per axis") {
    const GraspNoise noise{.translation_sigma_m = 0.0025, .rotation_sigma_rad = 0.015};
    const std::size_t n = 10;
    const auto stratum = [n](double cdf) { return std::min(n - 1, static_cast<std::size_t>(cdf * static_cast<double>(n))); };
    // Rayleigh CDF of a pair's radius, and the pair's direction.
    const auto radius_cdf = [](const Vector3& v) { return 1.0 - std::exp(-0.5 * (v.x() * v.x() + v.y() * v.y())); };
    const auto direction = [](const Vector3& v) { return std::atan2(v.y(), v.x()); };
    const double golden_angle = 2.0 * std::numbers::pi * (2.0 - std::numbers::phi);  // 137.5°
    for (const std::uint64_t seed : {1U, 2U, 3U}) {
        CAPTURE(seed);
        Rng rng(seed);
        const ParticleBelief b = sample_start_belief(Pose{}, noise, DofProjection::spatial5, n, rng, BeliefSampling::polar);
        std::vector<int> z(n, 0);
        std::vector<std::vector<double>> by_stratum(2, std::vector<double>(n, std::nan("")));  // lateral, tilt
        for (std::size_t i = 0; i < n; ++i) {
            const Vector3 t = b.grasp_error(i).position / noise.translation_sigma_m;
            const Vector3 r = rotation_log(b.grasp_error(i).orientation) / noise.rotation_sigma_rad;
            for (const auto& [pair, v] : {std::pair{0, t}, std::pair{1, r}}) {
                double& slot = by_stratum[static_cast<std::size_t>(pair)][stratum(radius_cdf(v))];
                CHECK(std::isnan(slot));  // one particle per radius stratum
                slot = direction(v);
            }
            ++z[stratum(0.5 * std::erfc(-t.z() / std::sqrt(2.0)))];
            CHECK(r.z() == 0.0);
        }
        for (const int h : z) CHECK(h == 1);
        for (const auto& angles : by_stratum)
            for (std::size_t k = 1; k < n; ++k) {
                CAPTURE(k);
                const double turn = std::remainder(angles[k] - angles[k - 1] - golden_angle, 2.0 * std::numbers::pi);
                CHECK(std::abs(turn) < 1e-9);
            }
    }
}

TEST_CASE("polar draws are still draws of the noise, and the default draw is unchanged by them") {
    const GraspNoise noise{.translation_sigma_m = 0.0025, .rotation_sigma_rad = 0.015};
    Rng rng(5);
    double sx = 0.0, sy = 0.0, sr = 0.0;
    std::size_t count = 0;
    for (int k = 0; k < 2000; ++k) {
        const ParticleBelief b = sample_start_belief(Pose{}, noise, DofProjection::spatial5, 10, rng, BeliefSampling::polar);
        for (std::size_t i = 0; i < b.particle_count(); ++i) {
            const Pose& e = b.grasp_error(i);
            sx += e.position.x() * e.position.x();
            sy += e.position.y() * e.position.y();
            sr += rotation_log(e.orientation).x() * rotation_log(e.orientation).x();
            ++count;
        }
    }
    CHECK(std::sqrt(sx / static_cast<double>(count)) == doctest::Approx(0.0025).epsilon(0.02));
    CHECK(std::sqrt(sy / static_cast<double>(count)) == doctest::Approx(0.0025).epsilon(0.02));
    CHECK(std::sqrt(sr / static_cast<double>(count)) == doctest::Approx(0.015).epsilon(0.02));
    // In 3 DoF (x, z, rotation about y) no pair is free: polar is the Latin hypercube, draw for draw.
    Rng a(7), b(7);
    const ParticleBelief lhs = sample_start_belief(Pose{}, noise, DofProjection::planar3, 10, a, BeliefSampling::stratified);
    const ParticleBelief polar = sample_start_belief(Pose{}, noise, DofProjection::planar3, 10, b, BeliefSampling::polar);
    CHECK(bitwise_equal(lhs, polar));
}

TEST_CASE("beliefs that descend from one start share one table of traits") {
    Rng rng(2);
    const ParticleBelief a = sample_start_belief(Pose{}, GraspNoise{}, DofProjection::planar3, 10, rng);
    const ParticleBelief b = a;
    REQUIRE(a.traits);
    CHECK(a.traits.get() == b.traits.get());
    CHECK(a.traits->size() == 10);
}

TEST_CASE("bitwise equality sees a grasp or a contact parameter that differs") {
    Rng rng(1);
    const ParticleBelief a = sample_start_belief(Pose{}, GraspNoise{}, DofProjection::planar3, 3, rng);
    ParticleBelief b = a;
    auto traits = *a.traits;
    traits[2].grasp_error.position.x() = std::nextafter(traits[2].grasp_error.position.x(), 1.0);
    b.traits = std::make_shared<const std::vector<ParticleTraits>>(traits);
    CHECK_FALSE(bitwise_equal(a, b));
    traits = *a.traits;
    traits[1].material.friction = 0.3;
    b.traits = std::make_shared<const std::vector<ParticleTraits>>(traits);
    CHECK_FALSE(bitwise_equal(a, b));
    b.traits = std::make_shared<const std::vector<ParticleTraits>>(*a.traits);
    CHECK(bitwise_equal(a, b));
}

TEST_CASE("contact spread: each parameter within its bounds, one per stratum when stratified") {
    ContactSpread spread;
    spread.friction = Bounds{0.2, 0.6};
    spread.stiffness_N_per_m = Bounds{1e4, 1e6};
    spread.damping_Ns_per_m = Bounds{10.0, 30.0};
    Rng rng(5);
    const ParticleBelief b = sample_start_belief(Pose{}, GraspNoise{}, DofProjection::planar3, 8, rng,
                                                 BeliefSampling::stratified, spread);
    std::vector<int> friction_hits(8, 0), stiffness_hits(8, 0);
    for (std::size_t i = 0; i < 8; ++i) {
        const ContactMaterial& m = b.traits_of(i).material;
        REQUIRE(m.friction);
        REQUIRE(m.stiffness_N_per_m);
        REQUIRE(m.damping_Ns_per_m);
        CHECK(*m.friction >= 0.2);
        CHECK(*m.friction < 0.6);
        CHECK(*m.damping_Ns_per_m >= 10.0);
        CHECK(*m.damping_Ns_per_m < 30.0);
        ++friction_hits[static_cast<std::size_t>((*m.friction - 0.2) / 0.4 * 8.0)];
        // log-uniform: strata are equal in log(stiffness)
        ++stiffness_hits[static_cast<std::size_t>((std::log10(*m.stiffness_N_per_m) - 4.0) / 2.0 * 8.0)];
    }
    for (std::size_t k = 0; k < 8; ++k) {
        CHECK(friction_hits[k] == 1);
        CHECK(stiffness_hits[k] == 1);
    }
}

TEST_CASE("contact spread: no spread draws nothing, so the grasps are those of a belief without it") {
    Rng with(3), without(3);
    ContactSpread friction_only;
    friction_only.friction = Bounds{0.1, 0.5};
    const ParticleBelief a = sample_start_belief(Pose{}, GraspNoise{}, DofProjection::planar3, 6, with,
                                                 BeliefSampling::stratified, friction_only);
    const ParticleBelief b =
        sample_start_belief(Pose{}, GraspNoise{}, DofProjection::planar3, 6, without, BeliefSampling::stratified);
    for (std::size_t i = 0; i < 6; ++i) {
        CHECK(pose_distance(a.grasp_error(i), b.grasp_error(i), 1.0) == 0.0);
        CHECK(a.traits_of(i).material.friction.has_value());
        CHECK(b.traits_of(i).material.nominal());
    }
}

TEST_CASE("contact spread: bounds that make no sense are refused by name") {
    ContactSpread s;
    s.friction = Bounds{0.5, 0.2};
    CHECK_THROWS_WITH(s.validate(), doctest::Contains("contact_spread.friction.max"));
    s.friction = Bounds{-0.1, 0.2};
    CHECK_THROWS_WITH(s.validate(), doctest::Contains("contact_spread.friction.min"));
    s.friction.reset();
    s.stiffness_N_per_m = Bounds{0.0, 1e5};
    s.damping_Ns_per_m = Bounds{1.0, 2.0};
    CHECK_THROWS_WITH(s.validate(), doctest::Contains("contact_spread.stiffness_N_per_m.min"));
    s.stiffness_N_per_m = Bounds{1e4, 1e5};
    s.damping_Ns_per_m.reset();
    CHECK_THROWS_WITH(s.validate(), doctest::Contains("contact_spread.damping_Ns_per_m"));
}
