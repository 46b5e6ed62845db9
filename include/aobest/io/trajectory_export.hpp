#pragma once
// Robot-ready output: a plan's set-point trajectory resampled at a command
// rate (default 200 Hz, the paper's KUKA iiwa command rate), as CSV or JSON,
// with the planning metadata. Poses and twists are those of the controlled
// frame (the part's frame for the nominal grasp), world coordinates; the
// robot's Cartesian impedance should use the same frame and gains.
//
// The JSON is nlohmann's: strings escaped as RFC 8259 says, numbers as JSON
// numbers written to round-trip. JSON has no NaN or infinity, and a
// trajectory with one is no trajectory to send to a robot, so both writers
// refuse a non-finite number (a sample, a control, a metadata value) with
// an InvalidInput naming it, before writing anything; metadata that is not
// known (a success rate never evaluated) is left out, not written as NaN.
// Strings must be UTF-8, as JSON text is; the CSV writes each metadata line
// with its control characters and backslashes escaped as JSON writes them,
// so that a name with a newline stays on its `#` line.

#include "aobest/assembly/particle_belief.hpp"
#include "aobest/assembly/set_point_ramp.hpp"
#include "aobest/errors.hpp"

#include "aobest/io/json.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace aobest {

struct TrajectorySample {
    double time_s = 0.0;
    Pose pose;
    Twist twist = Twist::Zero();
};

/// A metadata value: text, a number, or a whole number (a seed, a count).
using MetadataValue = std::variant<std::string, double, std::uint64_t>;

/// Key-value pairs written before the samples (scene, seed, cost, …).
using TrajectoryMetadata = std::vector<std::pair<std::string, MetadataValue>>;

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

inline constexpr const char* trajectory_columns =
    "time_s,x_m,y_m,z_m,qw,qx,qy,qz,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_radps";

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

inline std::vector<double> control_row(const SetPointRamp& u) {
    return {u.end_twist[0], u.end_twist[1], u.end_twist[2], u.end_twist[3], u.end_twist[4], u.end_twist[5],
            u.duration_s};
}

inline const std::vector<std::string>& column_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        const std::string columns = trajectory_columns;
        for (std::size_t begin = 0; begin <= columns.size();) {
            const std::size_t comma = std::min(columns.find(',', begin), columns.size());
            out.push_back(columns.substr(begin, comma - begin));
            begin = comma + 1;
        }
        return out;
    }();
    return names;
}

// Refuses, before anything is written, what JSON cannot hold: a non-finite
// number, a string that is not UTF-8, or a metadata key given twice (which
// JSON leaves open and the scene reader refuses).
inline void require_exportable(const std::vector<TrajectorySample>& samples, const TrajectoryMetadata& metadata,
                               const std::vector<SetPointRamp>& controls) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const std::vector<double> row = sample_row(samples[i]);
        for (std::size_t c = 0; c < row.size(); ++c)
            require_finite("samples[" + std::to_string(i) + "]." + column_names()[c], row[c]);
    }
    for (std::size_t i = 0; i < controls.size(); ++i) {
        const std::vector<double> row = control_row(controls[i]);
        for (std::size_t c = 0; c < row.size(); ++c)
            require_finite("controls[" + std::to_string(i) + "][" + std::to_string(c) + "]", row[c]);
    }
    const auto require_utf8 = [](const std::string& field, const std::string& text) {
        for (std::size_t i = 0; i < text.size();) {
            const std::size_t n = json::utf8_length(text, i);
            if (n == 0) refuse(field, "\"" + json::printable(text) + "\"", "is not UTF-8 text, which JSON needs");
            i += n;
        }
    };
    for (std::size_t i = 0; i < metadata.size(); ++i) {
        const auto& [key, value] = metadata[i];
        require_utf8("metadata key", key);
        for (std::size_t j = 0; j < i; ++j)
            if (metadata[j].first == key)
                throw InvalidInput("metadata." + key, "is given twice; a JSON object holds each member once");
        const std::string field = "metadata." + key;
        if (const auto* text = std::get_if<std::string>(&value)) require_utf8(field, *text);
        if (const auto* x = std::get_if<double>(&value)) require_finite(field, *x);
    }
}

inline nlohmann::ordered_json metadata_json(const MetadataValue& value) {
    return std::visit([](const auto& v) { return nlohmann::ordered_json(v); }, value);
}

// One line of the CSV's metadata: control characters and backslashes
// escaped as JSON escapes them, the rest (quotes, commas) as it is.
inline std::string csv_comment_text(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\\') {
            out += "\\\\";
        } else if (byte < 0x20) {
            const std::string escaped = nlohmann::json(std::string(1, c)).dump();
            out += escaped.substr(1, escaped.size() - 2);
        } else {
            out += c;
        }
    }
    return out;
}

inline std::string csv_comment_text(const MetadataValue& value) {
    if (const auto* text = std::get_if<std::string>(&value)) return csv_comment_text(*text);
    if (const auto* x = std::get_if<double>(&value)) return number(*x);
    return std::to_string(std::get<std::uint64_t>(value));
}

}  // namespace detail

/// CSV: metadata as `# key: value` lines (control characters and
/// backslashes escaped, so that each stays one line), a header line, one
/// row per sample.
inline void write_trajectory_csv(std::ostream& out, const std::vector<TrajectorySample>& samples,
                                 const TrajectoryMetadata& metadata) {
    detail::require_exportable(samples, metadata, {});
    for (const auto& [key, value] : metadata)
        out << "# " << detail::csv_comment_text(key) << ": " << detail::csv_comment_text(value) << '\n';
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
/// round-trip), from which it can be replayed exactly. Metadata values are
/// JSON strings or numbers as their type says. One metadata member, sample
/// and control to a line.
inline void write_trajectory_json(std::ostream& out, const std::vector<TrajectorySample>& samples,
                                  const TrajectoryMetadata& metadata, const std::vector<SetPointRamp>& controls = {}) {
    detail::require_exportable(samples, metadata, controls);
    using Json = nlohmann::ordered_json;
    out << "{\n  \"metadata\": {";
    for (std::size_t i = 0; i < metadata.size(); ++i)
        out << (i ? ",\n    " : "\n    ") << Json(metadata[i].first).dump() << ": "
            << detail::metadata_json(metadata[i].second).dump();
    out << "\n  },\n  \"columns\": " << Json(detail::column_names()).dump() << ",\n  \"samples\": [";
    for (std::size_t i = 0; i < samples.size(); ++i)
        out << (i ? ",\n    " : "\n    ") << Json(detail::sample_row(samples[i])).dump();
    out << "\n  ]";
    if (!controls.empty()) {
        out << ",\n  \"controls\": [";
        for (std::size_t i = 0; i < controls.size(); ++i)
            out << (i ? ",\n    " : "\n    ") << Json(detail::control_row(controls[i])).dump();
        out << "\n  ]";
    }
    out << "\n}\n";
}

}  // namespace aobest
