#pragma once
// The one random number generator of aobest. Planners own one, seeded by the
// user, and draw from it on one thread only, so a seed gives one tree whatever
// the number of threads. Distributions are written out here (not taken from
// <random>) because the standard leaves their algorithms to the library
// vendor: these give the same numbers with every compiler.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <utility>
#include <vector>

namespace aobest {

/// xoshiro256** (Blackman & Vigna), seeded through splitmix64.
class Rng {
public:
    using result_type = std::uint64_t;

    explicit Rng(std::uint64_t seed = 0) noexcept {
        for (auto& word : state_) word = splitmix64(seed);
    }

    static constexpr result_type min() noexcept { return 0; }
    static constexpr result_type max() noexcept { return std::numeric_limits<result_type>::max(); }

    result_type operator()() noexcept {
        const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
        const std::uint64_t t = state_[1] << 17;
        state_[2] ^= state_[0];
        state_[3] ^= state_[1];
        state_[1] ^= state_[2];
        state_[0] ^= state_[3];
        state_[2] ^= t;
        state_[3] = rotl(state_[3], 45);
        return result;
    }

    /// Uniform on [0, 1) with 53 random bits.
    double uniform() noexcept { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

    /// Uniform on [lo, hi).
    double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

    /// Uniform integer on [0, n), n > 0 (Lemire's multiply-shift, bias < 2^-64 * n).
    std::uint64_t below(std::uint64_t n) noexcept {
        __extension__ using Wide = unsigned __int128;  // GCC and Clang; not ISO C++
        return static_cast<std::uint64_t>((static_cast<Wide>((*this)()) * n) >> 64);
    }

    /// Standard normal by Box-Muller; uses two uniforms per call.
    double normal() noexcept {
        const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

    /// A seed for an independent stream, e.g. one per query or per evaluation.
    static std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) noexcept {
        std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
        return splitmix64(x);
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
    static std::uint64_t splitmix64(std::uint64_t& x) noexcept {
        std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    std::uint64_t state_[4]{};
};

/// 0, 1, …, count − 1 in a random order (Fisher-Yates): which stratum each
/// of `count` stratified draws takes.
[[nodiscard]] inline std::vector<std::size_t> shuffled_strata(std::size_t count, Rng& rng) {
    std::vector<std::size_t> strata(count);
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t i = count; i > 1; --i) std::swap(strata[i - 1], strata[rng.below(i)]);
    return strata;
}

}  // namespace aobest
