#pragma once
// The fields of one planning query in the harness's JSON files, shared by
// aobest-bench and aobest-campaign; each adds its own evaluation fields.

#include "json_writer.hpp"
#include "query.hpp"

namespace aobest::bench {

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
}

}  // namespace aobest::bench
