#pragma once
// The flags of the departures from the paper that aobest-bench and
// aobest-campaign share: scene-file members replaced (`--set`), the held-out
// check of B-EST's solutions and AO-x's shortcuts. Parsed in one place, so
// both programs accept and refuse the same values with the same words.

#include "cli.hpp"
#include "query.hpp"

#include <aobest/sampling/normal_quantile.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace aobest::bench {

constexpr const char* lever_flags_usage =
    R"(  --set MEMBER=JSON     replace a member of the scene file before it is read, e.g.
                        --set planner.goal_bias=0.3 --set cells.spread_m=0.001 (repeatable)
  --held-out M          est and best (a campaign: its B-EST lines): check each solution on M
                        held-out grasps and restart the tree until one reaches --held-out-min;
                        when time runs out, return the best checked (a departure from the
                        paper; default 0 = off)
  --held-out-min S      held-out success to accept, in (0, 1] (default 0.96)
  --held-out-confidence C
                        accept when the one-sided Wilson lower bound at confidence C, in
                        (0, 1), of the held-out rate reaches --held-out-min, instead of the
                        rate itself (default: the rate)
  --shortcut K          ao-best (a campaign: its AO-B-EST lines): K shortcut attempts on each
                        solution before the next round (straightened runs of segments, replayed
                        under isValid; a departure from the paper; default 0 = off)
)";

/// The flags `parse_lever_flags` reads.
inline const std::vector<std::string> lever_flag_names{"--set", "--held-out", "--held-out-min",
                                                       "--held-out-confidence", "--shortcut"};

struct LeverFlags {
    /// scene-file members to replace, as (dotted path, JSON text)
    std::vector<std::pair<std::string, std::string>> overrides;
    std::size_t held_out = 0;             ///< QueryOptions::held_out
    double held_out_min_success = 0.96;   ///< QueryOptions::held_out_min_success
    double held_out_z = 0.0;              ///< QueryOptions::held_out_z
    std::size_t shortcut_trials = 0;      ///< QueryOptions::shortcut_trials

    /// Puts the held-out check and the shortcuts into `options`.
    void apply_to(QueryOptions& options) const {
        options.held_out = held_out;
        options.held_out_min_success = held_out_min_success;
        options.held_out_z = held_out_z;
        options.shortcut_trials = shortcut_trials;
    }
};

/// One `--set` value, MEMBER=JSON, as (dotted path, JSON text); also how a
/// campaign file stores its `levers.set`.
[[nodiscard]] inline std::pair<std::string, std::string> parse_assignment(const std::string& assignment) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
        throw UsageError("--set: value '" + assignment + "' is not MEMBER=JSON (e.g. planner.goal_bias=0.3)");
    return {assignment.substr(0, equals), assignment.substr(equals + 1)};
}

/// The `--set MEMBER=JSON` flags, in order.
[[nodiscard]] inline std::vector<std::pair<std::string, std::string>> parse_set_flags(const Arguments& args) {
    std::vector<std::pair<std::string, std::string>> overrides;
    for (const std::string& assignment : args.all("--set")) overrides.push_back(parse_assignment(assignment));
    return overrides;
}

[[nodiscard]] inline LeverFlags parse_lever_flags(const Arguments& args) {
    LeverFlags flags;
    flags.overrides = parse_set_flags(args);
    flags.held_out = args.count("--held-out", 0);
    flags.held_out_min_success = args.positive("--held-out-min", 0.96);
    if (!(flags.held_out_min_success <= 1.0))
        throw UsageError("--held-out-min: value " + args.text("--held-out-min", "") + " must lie in (0, 1]");
    if (args.has("--held-out-confidence")) {
        const double confidence = args.positive("--held-out-confidence", 0.95);
        if (!(confidence < 1.0))
            throw UsageError("--held-out-confidence: value " + args.text("--held-out-confidence", "") +
                             " must lie in (0, 1)");
        if (flags.held_out == 0) throw UsageError("--held-out-confidence: needs --held-out M");
        flags.held_out_z = normal_quantile(confidence);
    }
    flags.shortcut_trials = args.count("--shortcut", 0);
    return flags;
}

}  // namespace aobest::bench
