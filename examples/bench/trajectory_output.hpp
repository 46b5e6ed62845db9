#pragma once
// Writes a solved query's set-point trajectory, resampled at `rate_hz`, as
// PREFIX.csv and PREFIX.json with the planning metadata (aobest-plan and
// the demo).

#include "cli.hpp"
#include "query.hpp"

#include <aobest/io/trajectory_export.hpp>

#include <fstream>
#include <string>

namespace aobest::bench {

struct TrajectoryOutput {
    std::string prefix;
    std::size_t samples = 0;
};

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
        std::ofstream out(prefix + extension);
        if (!out) throw UsageError("--out: cannot write '" + prefix + extension + "'");
        write(out, samples, metadata);
    }
    return {prefix, samples.size()};
}

}  // namespace aobest::bench
