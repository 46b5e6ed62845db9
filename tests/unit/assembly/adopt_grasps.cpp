#include "aobest/assembly/adopt_grasps.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace aobest;

namespace {

const GraspNoise noise{.translation_sigma_m = 0.002, .rotation_sigma_rad = 0.01};

// A grasp error `sigmas` standard deviations along x.
Pose along_x(double sigmas) { return {Vector3(sigmas * noise.translation_sigma_m, 0.0, 0.0), rotation_exp(Vector3::Zero())}; }

ParticleTraits traits(double sigmas, double friction) {
    ParticleTraits t{along_x(sigmas), {}};
    t.material.friction = friction;
    return t;
}

}  // namespace

TEST_CASE("a grasp error's size counts the free axes with noise, each in its own sigma") {
    const Pose e{Vector3(2.0 * noise.translation_sigma_m, 0.5, 0.0), rotation_exp(Vector3(0.0, 1.0 * noise.rotation_sigma_rad, 0.0))};
    // planar3 frees x, z and rotation about y: the 0.5 m along y is locked and does not count.
    CHECK(grasp_error_sigmas(e, noise, DofProjection::planar3) == doctest::Approx(std::sqrt(5.0)));
    CHECK(grasp_error_sigmas(e, {.translation_sigma_m = 0.002, .rotation_sigma_rad = 0.0}, DofProjection::planar3) ==
          doctest::Approx(2.0));
    CHECK(grasp_error_sigmas({Vector3::Zero(), rotation_exp(Vector3::Zero())}, noise, DofProjection::spatial5) == 0.0);
}

TEST_CASE("failed grasps replace the planning grasps nearest the nominal, nearest failures first") {
    const std::vector<ParticleTraits> planning{traits(3.0, 0.1), traits(0.5, 0.2), traits(2.0, 0.3), traits(1.0, 0.4)};
    const std::vector<Pose> failures{along_x(4.0), along_x(1.5), along_x(2.5)};
    const auto adopted = adopt_grasps(planning, failures, noise, DofProjection::planar3, 2);
    REQUIRE(adopted.size() == 4);
    auto sigmas = [](const ParticleTraits& t) { return grasp_error_sigmas(t.grasp_error, noise, DofProjection::planar3); };
    // 0.5 sigma makes way for the 1.5 sigma failure, 1 sigma for 2.5.
    CHECK(sigmas(adopted[0]) == doctest::Approx(3.0));
    CHECK(sigmas(adopted[1]) == doctest::Approx(1.5));
    CHECK(sigmas(adopted[2]) == doctest::Approx(2.0));
    CHECK(sigmas(adopted[3]) == doctest::Approx(2.5));
    // Each particle keeps its slot's contact material.
    for (std::size_t i = 0; i < planning.size(); ++i) CHECK(adopted[i].material.friction == planning[i].material.friction);

    SUBCASE("no more swaps than failures, nor than particles") {
        const auto one = adopt_grasps(planning, {along_x(4.0)}, noise, DofProjection::planar3, 3);
        CHECK(sigmas(one[1]) == doctest::Approx(4.0));
        CHECK(sigmas(one[3]) == doctest::Approx(1.0));
        const auto all = adopt_grasps(planning, {along_x(5), along_x(6), along_x(7), along_x(8), along_x(9)}, noise,
                                      DofProjection::planar3, 10);
        for (const auto& t : all) CHECK(sigmas(t) >= 5.0);
    }
    SUBCASE("none at zero, or without failures") {
        for (const auto& same : {adopt_grasps(planning, failures, noise, DofProjection::planar3, 0),
                                 adopt_grasps(planning, {}, noise, DofProjection::planar3, 2)})
            for (std::size_t i = 0; i < planning.size(); ++i)
                CHECK(same[i].grasp_error.position == planning[i].grasp_error.position);
    }
}

TEST_CASE("a failed grasp that is not a number is refused by name") {
    const std::vector<ParticleTraits> planning{traits(1.0, 0.3)};
    const Pose bad{Vector3(std::nan(""), 0.0, 0.0), rotation_exp(Vector3::Zero())};
    CHECK_THROWS_WITH_AS(adopt_grasps(planning, {bad}, noise, DofProjection::planar3, 1),
                         doctest::Contains("failed grasp position"), InvalidInput);
}

TEST_CASE("a start belief from traits puts each particle on its own grasp at rest") {
    const Pose start{Vector3(0.0, 0.0, 0.1), rotation_exp(Vector3::Zero())};
    const ParticleBelief b = start_belief_from_traits(start, {traits(1.0, 0.2), traits(-2.0, 0.4)});
    REQUIRE(b.particle_count() == 2);
    CHECK(b.particles[1].pose.position.x() == doctest::Approx(-2.0 * noise.translation_sigma_m));
    CHECK(b.particles[1].pose.position.z() == doctest::Approx(0.1));
    CHECK(b.traits_of(1).material.friction == 0.4);
    CHECK(b.particles[0].twist.isZero());
    CHECK_THROWS_WITH_AS(start_belief_from_traits(start, {}), doctest::Contains("particles"), InvalidInput);
}
