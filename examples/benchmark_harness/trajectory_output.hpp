#pragma once
// Writes a solved query's set-point trajectory, resampled at `rate_hz`, as
// PREFIX.csv and PREFIX.json with the planning metadata (aobest-plan and
// the demo).

#include "cli.hpp"
#include "output_file.hpp"
#include "query.hpp"

#include <aobest/io/trajectory_export.hpp>

#include <cmath>
#include <cstdint>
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
    app.add_option("--out", prefix,
                   "write PREFIX.csv and PREFIX.json, never over an input (default: " + default_prefix + ")")
        ->type_name("PREFIX");
}

/// Refuses, before planning, a PREFIX whose .csv or .json could not be
/// written or is one of `inputs`.
inline void require_writable_prefix(const std::string& prefix, const InputFiles& inputs) {
    for (const char* extension : {".csv", ".json"}) require_writable(prefix + extension, "--out", inputs);
}

/// `metadata` and what the record says of its plan: seed, cost, duration,
/// rate, and the strict rollout success when the plan was evaluated.
[[nodiscard]] inline TrajectoryMetadata plan_metadata(TrajectoryMetadata metadata, const QueryRecord& record,
                                                      double rate_hz) {
    metadata.insert(metadata.end(), {{"seed", record.seed},
                                     {"cost", record.cost},
                                     {"duration_s", record.plan_duration_s},
                                     {"rate_hz", rate_hz}});
    if (!std::isnan(record.eval_success)) metadata.emplace_back("rollout_success", record.eval_success);
    return metadata;
}

inline TrajectoryOutput write_plan_trajectory(const std::string& prefix, const Pose& start, double time_step_s,
                                              double rate_hz, const QueryRecord& record, TrajectoryMetadata metadata) {
    const auto samples = resample_set_points(SetPoint{start, Twist::Zero()}, record.controls, time_step_s, rate_hz);
    metadata = plan_metadata(std::move(metadata), record, rate_hz);
    OutputFile csv(prefix + ".csv", "--out");
    write_trajectory_csv(csv.stream(), samples, metadata);
    csv.commit();
    // The JSON also holds the controls, so that aobest-view can replay the plan exactly.
    OutputFile json(prefix + ".json", "--out");
    write_trajectory_json(json.stream(), samples, metadata, record.controls);
    json.commit();
    return {prefix, samples.size()};
}

}  // namespace aobest::bench
