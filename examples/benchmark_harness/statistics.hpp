#pragma once
// The two tests of the paper's Table I (Sec. VI-E), over Boost.Math's
// distributions: Fisher's exact test on the pooled trials of two planners
// ("on-line planning": every trial counts) and Welch's unequal-variance
// t-test on the per-plan success rates ("off-line planning": a plan is
// reused, so its mean is the sample). Both two-sided.

#include <aobest/errors.hpp>

#include <boost/math/distributions/hypergeometric.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace aobest::bench {

struct SuccessCount {
    std::size_t successes = 0;
    std::size_t trials = 0;
};

/// Two-sided p-value of Fisher's exact test on the 2×2 table [a; b] of
/// successes and failures: under equal success rates and the table's
/// margins, the probability of a table no more likely than the observed one.
/// Ties are taken within a relative 1e-7, as R's fisher.test does, so that
/// tables equal in exact arithmetic count alike.
[[nodiscard]] inline double fisher_exact_two_sided(SuccessCount a, SuccessCount b) {
    if (a.successes > a.trials)
        throw InvalidInput("fisher.a.successes", "value " + std::to_string(a.successes) + " exceeds the " +
                                                     std::to_string(a.trials) + " trials");
    if (b.successes > b.trials)
        throw InvalidInput("fisher.b.successes", "value " + std::to_string(b.successes) + " exceeds the " +
                                                     std::to_string(b.trials) + " trials");
    const auto total = static_cast<unsigned>(a.trials + b.trials);
    if (a.trials == 0 || b.trials == 0) return 1.0;
    // Successes in group a given all successes: hypergeometric with
    // `successes` marked items, a sample of a.trials out of all trials.
    const auto successes = static_cast<unsigned>(a.successes + b.successes);
    const boost::math::hypergeometric_distribution<double> table(successes, static_cast<unsigned>(a.trials), total);
    const auto [lowest, highest] = boost::math::support(table);
    const double observed = boost::math::pdf(table, static_cast<unsigned>(a.successes));
    double p = 0.0;
    for (auto k = static_cast<unsigned>(lowest); k <= static_cast<unsigned>(highest); ++k)
        if (const double pk = boost::math::pdf(table, k); pk <= observed * (1.0 + 1e-7)) p += pk;
    return std::min(1.0, p);
}

struct WelchResult {
    double t = 0.0;                  ///< (mean a − mean b) / standard error
    double degrees_of_freedom = 0.0; ///< Welch–Satterthwaite
    double p_value = 1.0;            ///< two-sided
};

/// Welch's t-test of equal means for two samples of at least two values each.
/// When both samples are constant the test is degenerate: p = 1 for equal
/// means, 0 otherwise (t = ±inf).
[[nodiscard]] inline WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
    const auto moments = [](const std::vector<double>& x, const char* field) {
        if (x.size() < 2)
            throw InvalidInput(std::string("welch.") + field,
                               std::to_string(x.size()) + " values, the test needs at least 2");
        double mean = 0.0;
        for (const double v : x) {
            if (!std::isfinite(v)) throw InvalidInput(std::string("welch.") + field, "a value is not finite");
            mean += v;
        }
        mean /= static_cast<double>(x.size());
        double squares = 0.0;
        for (const double v : x) squares += (v - mean) * (v - mean);
        return std::pair{mean, squares / static_cast<double>(x.size() - 1)};
    };
    const auto [mean_a, var_a] = moments(a, "a");
    const auto [mean_b, var_b] = moments(b, "b");
    const double na = static_cast<double>(a.size());
    const double nb = static_cast<double>(b.size());
    const double se2_a = var_a / na;
    const double se2_b = var_b / nb;
    WelchResult r;
    if (se2_a + se2_b == 0.0) {
        r.t = mean_a == mean_b ? 0.0 : std::copysign(INFINITY, mean_a - mean_b);
        r.p_value = mean_a == mean_b ? 1.0 : 0.0;
        return r;
    }
    r.t = (mean_a - mean_b) / std::sqrt(se2_a + se2_b);
    r.degrees_of_freedom = (se2_a + se2_b) * (se2_a + se2_b) / (se2_a * se2_a / (na - 1.0) + se2_b * se2_b / (nb - 1.0));
    const boost::math::students_t_distribution<double> student(r.degrees_of_freedom);
    r.p_value = 2.0 * boost::math::cdf(boost::math::complement(student, std::abs(r.t)));
    return r;
}

}  // namespace aobest::bench
