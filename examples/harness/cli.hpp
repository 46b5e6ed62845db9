#pragma once
// Command-line parsing for the example programs: `--name value` pairs, each
// flag's value checked as it is read; errors name the flag and the value.

#include <aobest/errors.hpp>

#include <charconv>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aobest::bench {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Arguments {
public:
    /// `flags` lists the accepted flags that take a value; `switches` those that do not.
    Arguments(int argc, char** argv, const std::vector<std::string>& flags, const std::vector<std::string>& switches) {
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            if (contains(switches, arg)) {
                values_[arg] = "";
                continue;
            }
            if (!contains(flags, arg)) throw UsageError("unknown option '" + arg + "' (see --help)");
            if (i + 1 >= argc) throw UsageError(arg + ": missing value");
            values_[arg] = argv[++i];
            every_[arg].push_back(values_[arg]);
        }
    }

    [[nodiscard]] bool has(const std::string& flag) const { return values_.count(flag) > 0; }

    /// Every value a repeatable flag was given, in order (`text` gives the last).
    [[nodiscard]] std::vector<std::string> all(const std::string& flag) const {
        const auto it = every_.find(flag);
        return it == every_.end() ? std::vector<std::string>{} : it->second;
    }

    [[nodiscard]] std::string text(const std::string& flag, const std::string& fallback) const {
        const auto it = values_.find(flag);
        return it == values_.end() ? fallback : it->second;
    }

    [[nodiscard]] std::uint64_t count(const std::string& flag, std::uint64_t fallback, std::uint64_t min = 0,
                                      std::uint64_t max = std::numeric_limits<std::uint64_t>::max()) const {
        const auto it = values_.find(flag);
        if (it == values_.end()) return fallback;
        std::uint64_t v = 0;
        const auto& s = it->second;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc{} || end != s.data() + s.size())
            throw UsageError(flag + ": value '" + s + "' is not a whole number");
        if (v < min) throw UsageError(flag + ": value '" + s + "' must be at least " + std::to_string(min));
        if (v > max) throw UsageError(flag + ": value '" + s + "' must be at most " + std::to_string(max));
        return v;
    }

    [[nodiscard]] double positive(const std::string& flag, double fallback) const {
        const auto it = values_.find(flag);
        if (it == values_.end()) return fallback;
        return parse_positive(flag, it->second);
    }

    /// A comma-separated list of positive numbers.
    [[nodiscard]] std::vector<double> positive_list(const std::string& flag) const {
        std::vector<double> out;
        const auto it = values_.find(flag);
        if (it == values_.end()) return out;
        std::string_view rest = it->second;
        while (!rest.empty()) {
            const auto comma = rest.find(',');
            out.push_back(parse_positive(flag, std::string(rest.substr(0, comma))));
            rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        }
        return out;
    }

private:
    static bool contains(const std::vector<std::string>& list, const std::string& s) {
        for (const auto& x : list)
            if (x == s) return true;
        return false;
    }

    static double parse_positive(const std::string& flag, const std::string& s) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc{} || end != s.data() + s.size())
            throw UsageError(flag + ": value '" + s + "' is not a number");
        if (!(v > 0.0) || v == std::numeric_limits<double>::infinity())
            throw UsageError(flag + ": value '" + s + "' must be a positive finite number");
        return v;
    }

    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> every_;
};

/// Runs a program's body, turning usage errors and refused input into a
/// message on stderr and exit code 2.
template <class Body>
int guarded_main(const char* program, Body&& body) {
    try {
        return body();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
    } catch (const aobest::InvalidInput& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
    }
    return 2;
}

}  // namespace aobest::bench
