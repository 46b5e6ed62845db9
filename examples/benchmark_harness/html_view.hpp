#pragma once
// One self-contained HTML page of a plan (aobest-view, and --html of
// aobest-plan and the demo): the scene's geometry, the set-point path and
// the particle clouds of a PlanReplay as JSON, inside the page template
// (examples/benchmark_harness/view/page.html and view.js) with Debian's three.js
// (libjs-three) inlined, so that the file opens from disk with no server and
// no network. Lengths are metres in the scene's frame; poses are stored as
// integers of `position_unit_m` and `quaternion_unit` to keep the page small,
// and the particles' contact points likewise (`normal_unit`, `force_unit_N`).

#include "cli.hpp"
#include "output_file.hpp"
#include "plan_trace.hpp"
#include "record_json.hpp"

#include <aobest/io/scene_file.hpp>
#include <aobest/io/trajectory_export.hpp>
#ifdef AOBEST_BENCH_WITH_MESHES
#include <aobest/io/mesh_file.hpp>
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace aobest::bench {

/// Where the page's parts are read from when a page is written: the
/// template's directory and three.js's (both set at configure time;
/// three.js's is empty when libjs-three was not found).
struct PageSources {
    std::string template_dir = AOBEST_VIEW_TEMPLATE_DIR;
    std::string three_dir = AOBEST_THREE_JS_DIR;
};

/// True when pages can be written (three.js was found at configure time).
[[nodiscard]] inline bool pages_available(const PageSources& sources = {}) { return !sources.three_dir.empty(); }

/// Refuses, naming `flag`, to write a page without three.js.
inline void require_pages_available(const std::string& flag, const PageSources& sources = {}) {
    if (!pages_available(sources))
        throw UsageError(flag + ": three.js was not found when aobest was configured (Debian: libjs-three, "
                                "bash cmake/install-deps.sh), so no page can be written");
}

inline constexpr double page_position_unit_m = 1e-4;  // 0.1 mm
inline constexpr double page_quaternion_unit = 1e-4;
inline constexpr double page_normal_unit = 1e-3;
inline constexpr double page_force_unit_N = 1e-2;
/// Contact points kept per particle and sample, the strongest of those
/// carrying a force: enough to see where and how hard a part is pushed,
/// and it bounds the page (a Bullet box on a face has 4 per manifold).
inline constexpr std::size_t page_contacts_per_particle = 3;

/// Whose contact points a page carries: the planning particles' cost the
/// Peg-3D page about 0.27 MB (14 %), the 50 fresh grasps' 1.3 MB more.
enum class PageContacts { none, planning, all };

namespace view_detail {

[[nodiscard]] inline std::string read_text(const std::string& path, const std::string& flag) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError(flag + ": cannot read '" + path + "', a part of the page");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A script inlined into <script> must not close the element itself.
inline void require_inlinable(const std::string& script, const std::string& path, const std::string& flag) {
    std::string lower = script;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (lower.find("</script") != std::string::npos)
        throw UsageError(flag + ": '" + path + "' holds '</script' and cannot be inlined into the page");
}

// The template with each marker replaced by its text; every marker must
// occur exactly once, and inserted text is never searched for markers.
[[nodiscard]] inline std::string fill_template(const std::string& page,
                                               const std::vector<std::pair<std::string, std::string>>& parts,
                                               const std::string& path, const std::string& flag) {
    std::vector<std::pair<std::size_t, std::size_t>> at;  // (position in page, part)
    for (std::size_t p = 0; p < parts.size(); ++p) {
        const std::size_t first = page.find(parts[p].first);
        if (first == std::string::npos || page.find(parts[p].first, first + 1) != std::string::npos)
            throw UsageError(flag + ": the page template '" + path + "' must hold " + parts[p].first + " exactly once");
        at.emplace_back(first, p);
    }
    std::sort(at.begin(), at.end());
    std::string out;
    std::size_t from = 0;
    for (const auto& [position, p] : at) {
        out.append(page, from, position - from);
        out += parts[p].second;
        from = position + parts[p].first.size();
    }
    out.append(page, from);
    return out;
}

[[nodiscard]] inline long long page_int(double x, double unit) { return std::llround(x / unit); }

[[nodiscard]] inline Json pose_ints(const Pose& pose) {
    const auto& q = pose.orientation;
    return {page_int(pose.position.x(), page_position_unit_m), page_int(pose.position.y(), page_position_unit_m),
            page_int(pose.position.z(), page_position_unit_m), page_int(q.w(), page_quaternion_unit),
            page_int(q.x(), page_quaternion_unit),  page_int(q.y(), page_quaternion_unit),
            page_int(q.z(), page_quaternion_unit)};
}

// Geometry stays in metres as written (exact, and small beside the clouds).
[[nodiscard]] inline Json pose_json(const Pose& pose) {
    const auto& q = pose.orientation;
    return {{"position_m", {pose.position.x(), pose.position.y(), pose.position.z()}},
            {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

[[nodiscard]] inline Json box_json(const Box& box) {
    return {{"box", {{"half_extents_m", {box.half_extents.x(), box.half_extents.y(), box.half_extents.z()}},
                     {"pose", pose_json(box.pose)}}}};
}

// A mesh as the file has its faces (its closed surfaces, triangulated), scaled and placed.
[[nodiscard]] inline Json mesh_json([[maybe_unused]] const MeshRef& mesh, const std::string& flag) {
#ifdef AOBEST_BENCH_WITH_MESHES
    Json positions = Json::array();
    Json triangles = Json::array();
    try {
        for (const MeshObject& object : read_mesh_file(mesh)) {
            const auto first = static_cast<int>(positions.size() / 3);
            for (const Vector3& v : object.mesh.vertices) {
                const Vector3 p = mesh.pose.position + mesh.pose.orientation * v;
                positions.insert(positions.end(), {p.x(), p.y(), p.z()});
            }
            for (const auto& t : object.mesh.triangles)
                for (const int v : t) triangles.push_back(first + v);
        }
    } catch (const InvalidInput& e) {
        throw UsageError(flag + ": " + e.what());
    }
    return {{"mesh", {{"positions_m", std::move(positions)}, {"triangles", std::move(triangles)}}}};
#else
    throw UsageError(flag + ": " + mesh.field + " is a mesh, which this build (without Assimp) cannot read");
#endif
}

[[nodiscard]] inline Json shapes_json(const std::vector<Box>& boxes, const std::vector<MeshRef>& meshes,
                                      const std::string& flag) {
    Json shapes = Json::array();
    for (const Box& b : boxes) shapes.push_back(box_json(b));
    for (const MeshRef& m : meshes) shapes.push_back(mesh_json(m, flag));
    return shapes;
}

[[nodiscard]] inline Json rounded(const std::vector<double>& values, double unit) {
    Json out = Json::array();
    for (const double x : values) out.push_back(static_cast<double>(std::llround(x / unit)) * unit);
    return out;
}

// Per sample, its contact points flat: particle, position (position
// units), normal (normal units), normal force (force units); at most
// `page_contacts_per_particle` per particle, the strongest first, and only
// those whose force shows on the page (at least one force unit).
[[nodiscard]] inline Json contacts_json(const CloudTrace& cloud) {
    Json samples = Json::array();
    std::vector<ContactPoint> strongest;
    for (const auto& sample : cloud.contacts) {
        Json flat = Json::array();
        for (std::size_t i = 0; i < sample.size(); ++i) {
            strongest.clear();
            for (const ContactPoint& c : sample[i])
                if (page_int(c.normal_force_N, page_force_unit_N) > 0) strongest.push_back(c);
            std::stable_sort(strongest.begin(), strongest.end(),
                             [](const ContactPoint& a, const ContactPoint& b) { return a.normal_force_N > b.normal_force_N; });
            strongest.resize(std::min(strongest.size(), page_contacts_per_particle));
            for (const ContactPoint& c : strongest) {
                flat.push_back(i);
                for (int a = 0; a < 3; ++a) flat.push_back(page_int(c.position_m[a], page_position_unit_m));
                for (int a = 0; a < 3; ++a) flat.push_back(page_int(c.normal[a], page_normal_unit));
                flat.push_back(page_int(c.normal_force_N, page_force_unit_N));
            }
        }
        samples.push_back(std::move(flat));
    }
    return samples;
}

[[nodiscard]] inline Json cloud_json(const CloudTrace& cloud, bool with_contacts) {
    Json poses = Json::array();
    for (const auto& sample : cloud.poses) {
        Json flat = Json::array();
        for (const Pose& p : sample)
            for (auto& x : pose_ints(p)) flat.push_back(std::move(x));
        poses.push_back(std::move(flat));
    }
    Json removed = Json::array();
    for (const auto& r : cloud.removed_at) removed.push_back(r ? Json(*r) : Json(nullptr));
    Json out = {{"count", cloud.removed_at.size()}, {"poses", std::move(poses)}, {"removed_at", std::move(removed)},
                {"mean_force_N", rounded(cloud.mean_force_N, 1e-3)}, {"spring_work_J", rounded(cloud.spring_work_J, 1e-7)},
                {"left_bounds_segment", cloud.left_bounds_segment ? Json(*cloud.left_bounds_segment) : Json(nullptr)}};
    if (with_contacts) out["contacts"] = contacts_json(cloud);
    return out;
}

[[nodiscard]] inline const char* outcome_name(GraspOutcome o) {
    switch (o) {
        case GraspOutcome::success: return "success";
        case GraspOutcome::over_limit: return "over-limit";
        case GraspOutcome::out_of_bounds: return "out-of-bounds";
        case GraspOutcome::outside_goal: break;
    }
    return "outside-goal";
}

}  // namespace view_detail

/// The page's data: everything view.js draws.
[[nodiscard]] inline Json page_data(const SceneFile& file, const PlanReplay& replay, const TrajectoryMetadata& metadata,
                                    double rate_hz, const std::string& flag,
                                    PageContacts contacts = PageContacts::planning) {
    Json meta = Json::object();
    for (const auto& [key, value] : metadata) meta[key] = std::visit([](const auto& v) { return Json(v); }, value);
    Json set_points = Json::array();
    for (const TrajectorySample& s : replay.set_points) set_points.push_back(view_detail::pose_ints(s.pose));
    const GoalBallParams& goal = file.task.goal;
    Json data = {{"format", "aobest-plan-page 1"},
                 {"metadata", std::move(meta)},
                 {"rate_hz", rate_hz},
                 {"position_unit_m", page_position_unit_m},
                 {"quaternion_unit", page_quaternion_unit},
                 {"normal_unit", page_normal_unit},
                 {"force_unit_N", page_force_unit_N},
                 {"limits", {{"max_force_N", file.task.assembly.limits.max_force_N},
                             {"max_torque_Nm", file.task.assembly.limits.max_torque_Nm}}},
                 {"environment", view_detail::shapes_json(file.environment, file.environment_meshes, flag)},
                 {"part", view_detail::shapes_json(file.part, file.part_meshes, flag)},
                 {"goal", {{"pose", view_detail::pose_json(goal.goal)}, {"radius_m", goal.radius_m}}},
                 {"set_point", std::move(set_points)},
                 {"planning", view_detail::cloud_json(replay.planning, contacts != PageContacts::none)}};
    if (!replay.fresh.strict.empty()) {
        Json fresh = view_detail::cloud_json(replay.fresh.cloud, contacts == PageContacts::all);
        for (const auto& [key, outcomes] : {std::pair{"strict", &replay.fresh.strict},
                                            std::pair{"as_executed", &replay.fresh.as_executed}}) {
            Json names = Json::array();
            for (const GraspOutcome o : *outcomes) names.push_back(view_detail::outcome_name(o));
            fresh[key] = std::move(names);
        }
        data["fresh"] = std::move(fresh);
    }
    return data;
}

/// The whole page as text.
[[nodiscard]] inline std::string page_text(const Json& data, const std::string& title, const std::string& flag,
                                           const PageSources& sources = {}) {
    require_pages_available(flag, sources);
    const std::vector<std::pair<std::string, std::string>> scripts{
        {"@THREE_JS@", sources.three_dir + "/three.min.js"},
        {"@ORBIT_CONTROLS_JS@", sources.three_dir + "/examples/js/controls/OrbitControls.js"},
        {"@VIEW_JS@", sources.template_dir + "/view.js"}};
    std::vector<std::pair<std::string, std::string>> parts;
    for (const auto& [marker, path] : scripts) {
        std::string text = view_detail::read_text(path, flag);
        view_detail::require_inlinable(text, path, flag);
        parts.emplace_back(marker, std::move(text));
    }
    // JSON inside <script> stays JSON with "</" written as "<\/".
    std::string json = data.dump();
    for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.insert(at + 1, "\\");
    std::string escaped_title;
    for (const char c : title) escaped_title += c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
    parts.emplace_back("@PLAN_DATA@", std::move(json));
    parts.emplace_back("@TITLE@", std::move(escaped_title));
    const std::string page_path = sources.template_dir + "/page.html";
    return view_detail::fill_template(view_detail::read_text(page_path, flag), parts, page_path, flag);
}

/// Writes the page to `path` whole (OutputFile); returns its size in bytes.
inline std::size_t write_page(const std::string& path, const std::string& flag, const Json& data,
                              const std::string& title) {
    const std::string text = page_text(data, title, flag);
    OutputFile out(path, flag);
    out.stream() << text;
    out.commit();
    return text.size();
}

}  // namespace aobest::bench
