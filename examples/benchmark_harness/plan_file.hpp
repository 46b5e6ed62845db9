#pragma once
// A plan as aobest-plan and the demo write it (PREFIX.json, trajectory
// export): its metadata and its controls, enough to replay it exactly; and
// the stored form of one control, shared with the campaign files.
// Errors name --plan, the file and what is wrong. Metadata values are read
// as written, strings or numbers (plans written before they were numbers
// hold strings), through nlohmann, which keeps a 64-bit seed exact where
// the scene reader's doubles would not.

#include "cli.hpp"

#include <aobest/assembly/set_point_ramp.hpp>
#include <aobest/errors.hpp>
#include <aobest/io/json.hpp>
#include <aobest/io/trajectory_export.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aobest::bench {

/// One stored control, [vx, vy, vz, wx, wy, wz, duration_s] as plan files and
/// campaign files write it; nothing when `segment` is not 7 numbers.
[[nodiscard]] inline std::optional<SetPointRamp> control_from_json(const json::Value& segment) {
    const auto* entries = std::get_if<json::Array>(&segment.data);
    if (entries == nullptr || entries->size() != 7) return std::nullopt;
    SetPointRamp ramp;
    for (std::size_t i = 0; i < 7; ++i) {
        if (!(*entries)[i].is_number()) return std::nullopt;
        const double x = std::get<double>((*entries)[i].data);
        if (i < 6) ramp.end_twist[static_cast<Eigen::Index>(i)] = x;
        else ramp.duration_s = x;
    }
    return ramp;
}

struct PlanFile {
    std::map<std::string, MetadataValue> metadata;
    std::vector<SetPointRamp> controls;

    /// The value of `key` as text (a number as it reads back), or empty.
    [[nodiscard]] std::string meta(const std::string& key) const {
        const auto at = metadata.find(key);
        if (at == metadata.end()) return {};
        if (const auto* text = std::get_if<std::string>(&at->second)) return *text;
        if (const auto* x = std::get_if<double>(&at->second)) return detail::describe(*x);
        return std::to_string(std::get<std::uint64_t>(at->second));
    }
};

/// The string and number members of a plan's "metadata", with their types.
[[nodiscard]] inline std::map<std::string, MetadataValue> read_plan_metadata(const std::string& path) {
    std::ifstream in(path);
    const nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    std::map<std::string, MetadataValue> out;
    if (!doc.is_object() || !doc.contains("metadata") || !doc["metadata"].is_object()) return out;
    for (const auto& [key, value] : doc["metadata"].items()) {
        if (value.is_string()) out[key] = value.get<std::string>();
        else if (value.is_number_unsigned()) out[key] = value.get<std::uint64_t>();
        else if (value.is_number()) out[key] = value.get<double>();
    }
    return out;
}

[[nodiscard]] inline PlanFile read_plan_file(const std::string& path, const std::string& flag = "--plan") {
    json::Value doc;
    try {
        doc = json::parse_file(path);
    } catch (const json::ParseError& e) {
        throw UsageError(flag + ": " + e.what());
    } catch (const InvalidInput& e) {  // the reader names scene files; this is a plan
        throw UsageError(flag + ": " + e.message());
    }
    auto refuse = [&](const std::string& why) { throw UsageError(flag + ": '" + path + "' " + why); };
    PlanFile plan;
    const json::Value* metadata = doc.find("metadata");
    if (metadata == nullptr || !metadata->is_object()) refuse("has no \"metadata\" object (is it a plan's PREFIX.json?)");
    plan.metadata = read_plan_metadata(path);
    const json::Value* controls = doc.find("controls");
    if (controls == nullptr || !controls->is_array())
        refuse("has no \"controls\" array: it was written before plans kept them; plan again with aobest-plan");
    for (const json::Value& segment : std::get<json::Array>(controls->data)) {
        const std::optional<SetPointRamp> ramp = control_from_json(segment);
        if (!ramp) refuse("line " + std::to_string(segment.line) + ": a control is 7 numbers (end twist, duration_s)");
        plan.controls.push_back(*ramp);
    }
    if (plan.controls.empty()) refuse("holds no controls");
    for (const char* key : {"scene", "backend", "planner", "particles", "seed"})
        if (plan.meta(key).empty()) refuse(std::string("has no metadata \"") + key + "\"");
    return plan;
}

}  // namespace aobest::bench
