#pragma once
// The harness programs' command lines, declared with CLI11: one declaration
// per flag gives its parsing, its check and its line of --help. The checks
// below read the text as written, because CLI11 2.1's own conversions wrap
// "-5" into an unsigned, saturate an overflow and accept "nan"; every error
// names the flag and the value.

#include <aobest/detail/thread_limit.hpp>
#include <aobest/errors.hpp>

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace aobest::bench {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A whole number in [min, max], as written: no sign, fraction or exponent.
[[nodiscard]] inline CLI::Validator whole_number(std::uint64_t min = 0,
                                                 std::uint64_t max = std::numeric_limits<std::uint64_t>::max()) {
    std::string range = ">= " + std::to_string(min);
    if (max != std::numeric_limits<std::uint64_t>::max()) range = "in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    return {[min, max](std::string& s) -> std::string {
                std::uint64_t v = 0;
                const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
                if (ec == std::errc::result_out_of_range)
                    return "value '" + s + "' must be at most " + std::to_string(max);
                if (ec != std::errc{} || end != s.data() + s.size()) return "value '" + s + "' is not a whole number";
                if (v < min) return "value '" + s + "' must be at least " + std::to_string(min);
                if (v > max) return "value '" + s + "' must be at most " + std::to_string(max);
                return {};
            },
            range, "whole_number"};
}

// The number `s` spells, whole: nothing before or after it.
[[nodiscard]] inline std::optional<double> read_number(const std::string& s) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

/// A positive finite number.
[[nodiscard]] inline CLI::Validator positive_number() {
    return {[](std::string& s) -> std::string {
                const auto v = read_number(s);
                if (!v) return "value '" + s + "' is not a number";
                if (!(*v > 0.0) || !std::isfinite(*v)) return "value '" + s + "' must be a positive finite number";
                return {};
            },
            "> 0", "positive_number"};
}

/// A number in (0, 1], or in (0, 1) with `below_one`.
[[nodiscard]] inline CLI::Validator fraction(bool below_one = false) {
    return CLI::Validator(
        [below_one](std::string& s) -> std::string {
            const auto v = read_number(s);
            if (!v) return "value '" + s + "' is not a number";
            if (!(*v > 0.0) || (below_one ? !(*v < 1.0) : !(*v <= 1.0)))
                return "value '" + s + "' must lie in " + (below_one ? "(0, 1)" : "(0, 1]");
            return {};
        },
        below_one ? "in (0, 1)" : "in (0, 1]", "fraction");
}

/// One of `names`, exactly.
[[nodiscard]] inline CLI::Validator one_of(std::vector<std::string> names) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return {[names, list](std::string& s) -> std::string {
                for (const auto& n : names)
                    if (s == n) return {};
                return "value '" + s + "' is not one of " + list;
            },
            "{" + list + "}", "one_of"};
}

/// A flag whose value is one of the names in `choices`, read into `target`
/// as the value beside that name; the default shown is `target`'s name.
template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, T& target,
                        std::vector<std::pair<std::string, T>> choices, const std::string& description) {
    std::vector<std::string> names;
    std::string current;
    for (const auto& [name, value] : choices) {
        names.push_back(name);
        if (value == target) current = name;
    }
    return app
        .add_option_function<std::string>(
            flag,
            [&target, choices](const std::string& written) {
                for (const auto& [name, value] : choices)
                    if (name == written) target = value;
            },
            description)
        ->check(one_of(names))
        ->default_str(current);
}

/// The items of `value`, a comma-separated list given to `flag`, as written.
/// Refuses an empty item (a leading, trailing or doubled comma), naming the
/// flag, the value and the item: "1,,2" is a slip, not the list 1,2.
[[nodiscard]] inline std::vector<std::string> list_items(const std::string& flag, const std::string& value) {
    std::vector<std::string> items;
    for (std::size_t start = 0;;) {
        const std::size_t comma = value.find(',', start);
        items.push_back(value.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (items.back().empty())
            throw UsageError(flag + " \"" + value + "\": item " + std::to_string(items.size()) + " is empty");
        if (comma == std::string::npos) return items;
        start = comma + 1;
    }
}

/// A flag taking comma-separated lists (`--cost-at 1,10`; repeated, or with
/// several values, their items in order), read into `target` in place of its
/// default. Each item must pass `item`; an error names the flag, the value
/// and the item. The one reader of every list flag of the tools.
template <class T>
CLI::Option* add_list_option(CLI::App& app, const std::string& flag, std::vector<T>& target, CLI::Validator item,
                             const std::string& description) {
    return app
        .add_option_function<std::vector<std::string>>(
            flag,
            [&target, flag, item](const std::vector<std::string>& values) {
                std::vector<T> read;
                for (const std::string& value : values) {
                    const std::vector<std::string> items = list_items(flag, value);
                    for (std::size_t i = 0; i < items.size(); ++i) {
                        std::string text = items[i];
                        if (const std::string error = item(text); !error.empty())
                            throw UsageError(flag + " \"" + value + "\": item " + std::to_string(i + 1) + ": " + error);
                        // The item's check has read it: the conversion cannot fail.
                        T v{};
                        if constexpr (std::is_same_v<T, std::string>)
                            v = text;
                        else if constexpr (std::is_floating_point_v<T>)
                            v = *read_number(text);
                        else
                            std::from_chars(text.data(), text.data() + text.size(), v);
                        read.push_back(v);
                    }
                }
                target = std::move(read);
            },
            description)
        ->type_name("LIST")
        ->take_all();
}

/// --help with each description wrapped to the width of a terminal, beside
/// its flag (CLI11 2.1 prints a description as one line, however long).
class WrappingFormatter : public CLI::Formatter {
public:
    static constexpr std::size_t line_width = 100;

    std::string make_option_desc(const CLI::Option* option) const override {
        return wrap(CLI::Formatter::make_option_desc(option), line_width - get_column_width());
    }
    std::string make_description(const CLI::App* app) const override {
        return wrap(app->get_description(), line_width) + "\n\n";
    }

private:
    // Breaks `text` at spaces into lines of at most `width` characters.
    static std::string wrap(const std::string& text, std::size_t width) {
        std::string out;
        std::size_t line = 0;
        std::size_t start = 0;
        while (start < text.size()) {
            std::size_t end = text.find(' ', start);
            if (end == std::string::npos) end = text.size();
            const std::string word = text.substr(start, end - start);
            if (line > 0 && line + 1 + word.size() > width) {
                out += '\n';
                line = 0;
            } else if (line > 0) {
                out += ' ';
                ++line;
            }
            out += word;
            line += word.size();
            start = end + 1;
        }
        return out;
    }
};

/// --threads T, in [1, max_threads].
inline CLI::Option* add_threads_flag(CLI::App& app, std::size_t& threads, const std::string& description) {
    return app.add_option("--threads", threads, description)
        ->type_name("T")
        ->check(whole_number(1, aobest::max_threads))
        ->capture_default_str();
}

/// A program's command line: --help, and the policy every flag shares (the
/// last of a repeated flag wins; lists are declared with `take_all`).
class CommandLine : public CLI::App {
public:
    CommandLine(const std::string& program, const std::string& description) : CLI::App(description, program) {
        option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        formatter(std::make_shared<WrappingFormatter>());
        get_formatter()->column_width(34);
    }

    /// Parses `argv` into the declarations. Returns false when --help was
    /// asked for, after printing the help to standard output if
    /// `print_help`. A parse error becomes a UsageError that names the flag
    /// and the value.
    bool read(int argc, char** argv, bool print_help = true) {
        try {
            parse(argc, argv);
            return true;
        } catch (const CLI::CallForHelp&) {
            if (print_help) std::cout << help();
            return false;
        } catch (const CLI::ExtrasError&) {
            std::string extras;
            for (const auto& a : remaining()) extras += (extras.empty() ? "'" : " '") + a + "'";
            throw UsageError("unknown option or extra argument " + extras + " (see --help)");
        } catch (const CLI::ParseError& e) {
            throw UsageError(std::string(e.what()) + " (see --help)");
        }
    }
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

/// Prints `line` to standard error the first time this process is given it:
/// a scene is converted once per model, and again for every query of a
/// campaign, but a note about it is news once.
inline void say_once(const std::string& line) {
    static std::mutex guard;
    static std::set<std::string> said;
    const std::lock_guard lock(guard);
    if (said.insert(line).second) std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace aobest::bench
