// The Table I tests against published values: R's documented examples and
// the paper's own table, recomputed from its success rates.
#include "statistics.hpp"

#include <doctest/doctest.h>

using namespace aobest::bench;

TEST_CASE("Fisher's exact test gives R's two-sided p-value for the tea-tasting table") {
    // fisher.test(matrix(c(3, 1, 1, 3), 2)): p-value = 0.4857
    CHECK(fisher_exact_two_sided({3, 4}, {1, 4}) == doctest::Approx(0.4857142857).epsilon(1e-9));
    CHECK(fisher_exact_two_sided({1, 4}, {3, 4}) == doctest::Approx(0.4857142857).epsilon(1e-9));
}

TEST_CASE("Fisher's exact test reproduces the paper's Table I from its success rates over 70 trials") {
    // Peg-5D 67 % against 96 %, Rail-3D 51 % against 90 %, Puzzle-5D 54 % against 90 %.
    CHECK(fisher_exact_two_sided({47, 70}, {67, 70}) == doctest::Approx(1.63e-5).epsilon(0.01));
    CHECK(fisher_exact_two_sided({36, 70}, {63, 70}) == doctest::Approx(6.81e-7).epsilon(0.01));
    CHECK(fisher_exact_two_sided({38, 70}, {63, 70}) == doctest::Approx(3.40e-6).epsilon(0.01));
}

TEST_CASE("Fisher's exact test: equal tables give 1, and impossible counts are refused by name") {
    CHECK(fisher_exact_two_sided({5, 10}, {5, 10}) == doctest::Approx(1.0));
    CHECK(fisher_exact_two_sided({0, 5}, {0, 5}) == doctest::Approx(1.0));
    CHECK_THROWS_WITH_AS(static_cast<void>(fisher_exact_two_sided({6, 5}, {0, 5})), doctest::Contains("fisher.a.successes: value 6"),
                         aobest::InvalidInput);
}

TEST_CASE("Welch's t-test gives R's result for the sleep data") {
    // t.test(extra ~ group, data = sleep): t = -1.8608, df = 17.776, p-value = 0.07939
    const std::vector<double> drug1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
    const std::vector<double> drug2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
    const WelchResult r = welch_t_test(drug1, drug2);
    CHECK(r.t == doctest::Approx(-1.8608).epsilon(1e-4));
    CHECK(r.degrees_of_freedom == doctest::Approx(17.776).epsilon(1e-4));
    CHECK(r.p_value == doctest::Approx(0.07939).epsilon(1e-3));
}

TEST_CASE("Welch's t-test: constant samples are degenerate, short or non-finite samples are refused") {
    CHECK(welch_t_test({1.0, 1.0}, {1.0, 1.0}).p_value == 1.0);
    CHECK(welch_t_test({1.0, 1.0}, {0.0, 0.0}).p_value == 0.0);
    CHECK_THROWS_WITH_AS(static_cast<void>(welch_t_test({1.0}, {0.0, 1.0})), doctest::Contains("welch.a: 1 values"), aobest::InvalidInput);
    CHECK_THROWS_WITH_AS(static_cast<void>(welch_t_test({1.0, 2.0}, {0.0, NAN})), doctest::Contains("welch.b: a value is not finite"),
                         aobest::InvalidInput);
}
