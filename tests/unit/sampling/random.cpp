#include "aobest/sampling/random.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace aobest;

TEST_CASE("one seed gives one sequence, another seed another") {
    Rng a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const auto x = a();
        CHECK(x == b());
        differs = differs || x != c();
    }
    CHECK(differs);
}

TEST_CASE("uniform, below and normal have the right ranges and moments") {
    Rng rng(7);
    constexpr int n = 200000;
    double sum = 0.0, sum2 = 0.0, usum = 0.0;
    std::vector<int> buckets(5, 0);
    for (int i = 0; i < n; ++i) {
        const double u = rng.uniform();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        usum += u;
        const auto k = rng.below(5);
        REQUIRE(k < 5);
        ++buckets[k];
        const double z = rng.normal();
        sum += z;
        sum2 += z * z;
    }
    CHECK(usum / n == doctest::Approx(0.5).epsilon(0.01));
    CHECK(sum / n == doctest::Approx(0.0).scale(1.0).epsilon(0.01));
    CHECK(sum2 / n == doctest::Approx(1.0).epsilon(0.02));
    for (const int count : buckets) CHECK(count == doctest::Approx(n / 5.0).epsilon(0.03));
}

TEST_CASE("derived seeds give independent streams") {
    CHECK(Rng::derive_seed(1, 0) != Rng::derive_seed(1, 1));
    CHECK(Rng::derive_seed(1, 0) != Rng::derive_seed(2, 0));
    CHECK(Rng::derive_seed(5, 3) == Rng::derive_seed(5, 3));
}
