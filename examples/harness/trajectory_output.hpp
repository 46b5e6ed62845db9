#pragma once
// Writes a solved query's set-point trajectory, resampled at `rate_hz`, as
// PREFIX.csv and PREFIX.json with the planning metadata (aobest-plan and
// the demo).

#include "cli.hpp"
#include "output_file.hpp"
#include "query.hpp"

#include <aobest/io/trajectory_export.hpp>

#include <string>

namespace aobest::bench {

struct TrajectoryOutput {
    std::string prefix;
    std::size_t samples = 0;
};

/// The flags of the written trajectory: --rate HZ and --out PREFIX.
inline void add_trajectory_flags(CLI::App& app, double& rate_hz, std::string& prefix, const std::string& default_prefix) {
    app.add_option("--rate", rate_hz, "command rate of the written trajectory in Hz")
        ->type_name("HZ")
        ->check(positive_number())
        ->capture_default_str();
    app.add_option("--out", prefix, "write PREFIX.csv and PREFIX.json (default: " + default_prefix + ")")
        ->type_name("PREFIX");
}

/// Refuses, before planning, a PREFIX whose .csv or .json could not be written.
inline void require_writable_prefix(const std::string& prefix) {
    for (const char* extension : {".csv", ".json"}) require_writable(prefix + extension, "--out");
}

inline TrajectoryOutput write_plan_trajectory(const std::string& prefix, const Pose& start, double time_step_s,
                                              double rate_hz, const QueryRecord& record, TrajectoryMetadata metadata) {
    const auto samples = resample_set_points(SetPoint{start, Twist::Zero()}, record.controls, time_step_s, rate_hz);
    metadata.insert(metadata.end(), {{"seed", std::to_string(record.seed)},
                                     {"cost", detail::describe(record.cost)},
                                     {"duration_s", detail::describe(record.plan_duration_s)},
                                     {"rate_hz", detail::describe(rate_hz)},
                                     {"rollout_success", detail::describe(record.eval_success)}});
    for (const auto& [extension, write] :
         {std::pair{".csv", &write_trajectory_csv}, std::pair{".json", &write_trajectory_json}}) {
        OutputFile out(prefix + extension, "--out");
        write(out.stream(), samples, metadata);
        out.commit();
    }
    return {prefix, samples.size()};
}

}  // namespace aobest::bench
