#pragma once
// The fields of one planning query in the harness's JSON files, shared by
// aobest-bench and aobest-campaign; each adds its own evaluation fields.

#include "json_writer.hpp"
#include "query.hpp"

#include <limits>
#include <vector>

namespace aobest::bench {

/// Grasp errors as {"position_m": [[x, y, z], ...], "rotation_rad": [[rx, ry, rz], ...]} (rotation vectors).
inline void write_grasps(JsonWriter& json, const std::vector<Pose>& grasps) {
    json.begin_object();
    json.key("position_m").begin_array();
    for (const Pose& g : grasps) {
        json.begin_array();
        for (int a = 0; a < 3; ++a) json.value(g.position[a]);
        json.end_array();
    }
    json.end_array();
    json.key("rotation_rad").begin_array();
    for (const Pose& g : grasps) {
        const Vector3 v = rotation_log(g.orientation);
        json.begin_array();
        for (int a = 0; a < 3; ++a) json.value(v[a]);
        json.end_array();
    }
    json.end_array();
    json.end_object();
}

/// Writes the query's fields into the JSON object the caller has opened.
inline void write_query_fields(JsonWriter& json, const QueryRecord& r) {
    json.field("seed", static_cast<std::size_t>(r.seed)).field("solved", r.solved);
    json.field("time_to_first_s", r.time_to_first_s).field("cost", r.cost);
    json.key("cost_history").begin_array();
    for (const auto& [t, c] : r.cost_history) json.begin_array().value(t).value(c).end_array();
    json.end_array();
    json.field("iterations", r.iterations).field("nodes", r.nodes);
    if (r.solved) json.field("iterations_to_first", r.iterations_to_first);
    const ExpansionStats& e = r.expansions;
    json.key("expansions").begin_object();
    json.field("accepted", e.accepted).field("out_of_bounds", e.out_of_bounds).field("too_long", e.too_long);
    json.field("over_cost", e.over_cost).field("too_few_survivors", e.too_few_survivors);
    json.field("abandoned", e.abandoned);
    json.end_object();
    json.field("plan_duration_s", r.plan_duration_s).field("segments", r.controls.size());
    json.key("planning_grasps");
    write_grasps(json, r.planning_grasps);
}

/// An evaluation's rollouts, one column per field: the grasp errors
/// (`write_grasps`), the peak |force| (N) and |torque| (N m) of
/// h as executed, the segment by whose end the strict reading removed the
/// rollout (null: never), the final distance from the goal (m), and whether
/// it ended assembled (in the goal at rest).
inline void write_rollouts(JsonWriter& json, const std::vector<RolloutRecord>& records) {
    json.begin_object();
    std::vector<Pose> grasps;
    for (const auto& r : records) grasps.push_back(r.grasp_error);
    json.key("grasps");
    write_grasps(json, grasps);
    json.key("peak_force_N").begin_array();
    for (const auto& r : records) json.value(r.peak.force_N);
    json.end_array();
    json.key("peak_torque_Nm").begin_array();
    for (const auto& r : records) json.value(r.peak.torque_Nm);
    json.end_array();
    json.key("over_limit_segment").begin_array();
    for (const auto& r : records) {
        if (r.over_limit_segment)
            json.value(*r.over_limit_segment);
        else
            json.value(std::numeric_limits<double>::quiet_NaN());
    }
    json.end_array();
    json.key("goal_distance_m").begin_array();
    for (const auto& r : records) json.value(r.goal_distance_m);
    json.end_array();
    json.key("assembled").begin_array();
    for (const auto& r : records) json.value(r.assembled);
    json.end_array();
    json.end_object();
}

}  // namespace aobest::bench
