#include "aobest/errors.hpp"
#include "aobest/sampling/normal_quantile.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace aobest;

TEST_CASE("the normal quantile inverts the normal CDF to double precision, tails included") {
    CHECK(normal_quantile(0.5) == doctest::Approx(0.0).epsilon(1e-15));
    CHECK(normal_quantile(0.975) == doctest::Approx(1.959963984540054).epsilon(1e-14));
    CHECK(normal_quantile(0.025) == doctest::Approx(-1.959963984540054).epsilon(1e-14));
    CHECK(normal_quantile(1e-10) == doctest::Approx(-6.361340902404056).epsilon(1e-12));
    for (double p = 1e-12; p < 1.0; p = p < 0.01 ? p * 10.0 : p + 0.01) {
        CAPTURE(p);
        const double back = 0.5 * std::erfc(-normal_quantile(p) / std::sqrt(2.0));
        CHECK(back == doctest::Approx(p).epsilon(1e-13));
    }
}

TEST_CASE("the normal quantile refuses p outside (0, 1) and NaN") {
    for (const double p : {0.0, 1.0, -0.5, std::numeric_limits<double>::quiet_NaN()}) {
        CAPTURE(p);
        CHECK_THROWS_AS((void)normal_quantile(p), InvalidInput);
    }
}
