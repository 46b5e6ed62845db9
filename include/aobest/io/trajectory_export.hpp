#pragma once
// Robot-ready output: a plan's set-point trajectory resampled at a command
// rate (default 200 Hz, the paper's KUKA iiwa command rate), as CSV or JSON,
// with the planning metadata. Poses and twists are those of the controlled
// frame (the part's frame for the nominal grasp), world coordinates; the
// robot's Cartesian impedance should use the same frame and gains.

#include "aobest/belief/particle_belief.hpp"
#include "aobest/errors.hpp"
#include "aobest/sampling/set_point_ramp.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace aobest {

struct TrajectorySample {
    double time_s = 0.0;
    Pose pose;
    Twist twist = Twist::Zero();
};

/// Key-value pairs written before the samples (scene, seed, cost, …).
using TrajectoryMetadata = std::vector<std::pair<std::string, std::string>>;

/// The set point at times 0, 1/rate, 2/rate, … up to the end of the plan (the
/// end itself included), interpolated linearly (slerp for rotations) between
/// the dynamics' time steps.
[[nodiscard]] inline std::vector<TrajectorySample> resample_set_points(const SetPoint& start,
                                                                       const std::vector<SetPointRamp>& controls,
                                                                       double time_step_s, double rate_hz = 200.0) {
    require_positive("time_step_s", time_step_s);
    require_positive("rate_hz", rate_hz);
    std::vector<SetPoint> steps{start};
    std::vector<SetPoint> segment;
    for (std::size_t i = 0; i < controls.size(); ++i) {
        const double n = std::round(controls[i].duration_s / time_step_s);
        if (!(n >= 1.0))
            detail::refuse("controls[" + std::to_string(i) + "].duration_s", detail::describe(controls[i].duration_s),
                           "is shorter than one time step");
        ramp_set_points(steps.back(), controls[i], static_cast<std::size_t>(n), time_step_s, segment);
        steps.insert(steps.end(), segment.begin() + 1, segment.end());
    }
    const double end_s = static_cast<double>(steps.size() - 1) * time_step_s;
    std::vector<TrajectorySample> out;
    const auto count = static_cast<std::size_t>(std::floor(end_s * rate_hz + 1e-9));
    for (std::size_t k = 0; k <= count; ++k) {
        const double t = static_cast<double>(k) / rate_hz;
        const double u = t / time_step_s;
        const auto i = std::min(static_cast<std::size_t>(std::floor(u)), steps.size() - 1);
        const std::size_t j = std::min(i + 1, steps.size() - 1);
        const double a = u - static_cast<double>(i);
        TrajectorySample s;
        s.time_s = t;
        s.pose.position = (1.0 - a) * steps[i].pose.position + a * steps[j].pose.position;
        s.pose.orientation = steps[i].pose.orientation.slerp(a, steps[j].pose.orientation);
        s.twist = (1.0 - a) * steps[i].twist + a * steps[j].twist;
        out.push_back(s);
    }
    if (out.empty() || out.back().time_s < end_s - 1e-12) out.push_back({end_s, steps.back().pose, steps.back().twist});
    return out;
}

namespace detail {

inline std::string number(double v) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return {buffer, end};
}

inline std::vector<double> sample_row(const TrajectorySample& s) {
    const auto& q = s.pose.orientation;
    return {s.time_s,     s.pose.position.x(), s.pose.position.y(), s.pose.position.z(), q.w(), q.x(), q.y(), q.z(),
            s.twist[0], s.twist[1],          s.twist[2],          s.twist[3],          s.twist[4], s.twist[5]};
}

inline std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

}  // namespace detail

inline constexpr const char* trajectory_columns =
    "time_s,x_m,y_m,z_m,qw,qx,qy,qz,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_radps";

/// CSV: metadata as `# key: value` lines, a header line, one row per sample.
inline void write_trajectory_csv(std::ostream& out, const std::vector<TrajectorySample>& samples,
                                 const TrajectoryMetadata& metadata) {
    for (const auto& [key, value] : metadata) out << "# " << key << ": " << value << '\n';
    out << trajectory_columns << '\n';
    for (const auto& s : samples) {
        const auto row = detail::sample_row(s);
        for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << detail::number(row[c]);
        out << '\n';
    }
}

/// JSON: {"metadata": {...}, "columns": [...], "samples": [[...], ...]}, and
/// with `controls` also "controls": [[vx, vy, vz, wx, wy, wz, duration_s], ...],
/// the plan itself (each segment's end twist and duration, written to
/// round-trip), from which it can be replayed exactly.
inline void write_trajectory_json(std::ostream& out, const std::vector<TrajectorySample>& samples,
                                  const TrajectoryMetadata& metadata, const std::vector<SetPointRamp>& controls = {}) {
    out << "{\n  \"metadata\": {";
    for (std::size_t i = 0; i < metadata.size(); ++i)
        out << (i ? ",\n    " : "\n    ") << detail::json_string(metadata[i].first) << ": "
            << detail::json_string(metadata[i].second);
    out << "\n  },\n  \"columns\": [";
    const std::string columns = trajectory_columns;
    std::size_t begin = 0;
    for (bool first = true; begin <= columns.size(); first = false) {
        const std::size_t comma = std::min(columns.find(',', begin), columns.size());
        out << (first ? "" : ", ") << '"' << columns.substr(begin, comma - begin) << '"';
        begin = comma + 1;
    }
    out << "],\n  \"samples\": [";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto row = detail::sample_row(samples[i]);
        out << (i ? ",\n    [" : "\n    [");
        for (std::size_t c = 0; c < row.size(); ++c) out << (c ? ", " : "") << detail::number(row[c]);
        out << ']';
    }
    out << "\n  ]";
    if (!controls.empty()) {
        out << ",\n  \"controls\": [";
        for (std::size_t i = 0; i < controls.size(); ++i) {
            out << (i ? ",\n    [" : "\n    [");
            for (Eigen::Index c = 0; c < 6; ++c) out << detail::number(controls[i].end_twist[c]) << ", ";
            out << detail::number(controls[i].duration_s) << ']';
        }
        out << "\n  ]";
    }
    out << "\n}\n";
}

}  // namespace aobest
