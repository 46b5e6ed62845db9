#pragma once
// Scene files: one JSON document holding an assembly problem — geometry
// (boxes and mesh files), start and goal, uncertainty, gains, wrench limits, DoF projection
// and the planner's budget. The format is documented in docs/scene-files.md;
// the member names are those of the C++ parameter structs, so an error
// names the same field either way. A malformed or physically invalid file is
// refused with the field, the file and line, and the value.

#include "aobest/assembly/assembly_task.hpp"
#include "aobest/assembly/impedance.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/box.hpp"
#include "aobest/geometry/box_overlap.hpp"
#include "aobest/io/json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace aobest {

/// Contact settings. Friction is every backend's; what only one backend
/// uses is that backend's own section of the file, `contact.<backend>`, kept
/// here as written and read by the backend (e.g. backends/bullet/settings.hpp
/// with `read_contact_section`), so that a new engine needs no change here.
struct ContactSettings {
    double friction = 0.3;  ///< Coulomb μ between part and environment, >= 0
    /// Each object member of `contact` but the generic ones, by its name, as
    /// written (its values keep their lines for the backend's errors).
    std::map<std::string, json::Value> sections;
};

/// What becomes of a mesh object that is not convex (io/mesh_pieces.hpp):
/// it is cut into exact convex pieces, or the scene is refused with its
/// concavity. Never its convex hull, which would fill a notch or a hole.
enum class ConcavePolicy { decompose, refuse };

[[nodiscard]] constexpr std::string_view to_string(ConcavePolicy policy) noexcept {
    return policy == ConcavePolicy::decompose ? "decompose" : "refuse";
}

/// A mesh file placed in the part's or the environment's frame; read by the
/// backend that uses it (io/mesh_file.hpp, io/mesh_pieces.hpp).
struct MeshRef {
    std::string path;    ///< resolved against the scene file's directory
    double scale = 1.0;  ///< file units to metres (0.001 for millimetres), > 0
    Pose pose;
    ConcavePolicy concave = ConcavePolicy::decompose;
    std::string field;   ///< where it was given, e.g. "part.meshes[0]", for errors
};

struct SceneFile {
    std::string source;                 ///< the file it was read from
    AssemblyTask task;
    std::vector<Box> part;              ///< the grasped part, boxes in its centre-of-mass frame
    double part_mass_kg = 0.1;
    ApparentInertia apparent_inertia;
    std::vector<MeshRef> part_meshes;   ///< more of the part, as convex pieces
    std::vector<Box> environment;       ///< the static geometry
    std::vector<MeshRef> environment_meshes;
    double time_step_s = 1e-3;          ///< the physics step plans are executed and evaluated at
    double plan_time_step_s = 1e-3;     ///< the step planning integrates at (`planner.time_step_s`)
    ContactSettings contact;
    std::size_t particles = 10;         ///< N of B-EST
    double time_budget_s = 60.0;        ///< planning budget per query
    /// The line of every field read, under its dotted path (errors found
    /// after reading, e.g. by a backend, are placed with `located`).
    std::map<std::string, std::size_t> field_lines;

    /// `error` with the file and line of its field, else of the nearest
    /// enclosing object the file gave, e.g. "(peg.json:12)".
    [[nodiscard]] InvalidInput located(const InvalidInput& error) const {
        auto line = field_lines.find(error.field());
        for (std::string prefix = error.field(); line == field_lines.end() && !prefix.empty();) {
            const auto cut = prefix.find_last_of(".[");
            prefix = cut == std::string::npos ? std::string() : prefix.substr(0, cut);
            line = field_lines.find(prefix);
        }
        const std::string where = line != field_lines.end() ? source + ":" + std::to_string(line->second) : source;
        return {error.field(), error.message() + " (" + where + ")"};
    }

    /// The scene as the planner integrates it: stepped at `planner.time_step_s`.
    /// Build the planning engine from it and the executing one (rollouts,
    /// checks) from the file itself.
    [[nodiscard]] SceneFile planning_scene() const {
        SceneFile planning = *this;
        planning.time_step_s = plan_time_step_s;
        return planning;
    }

    /// For backends that take boxes only: refuses the first mesh, naming its
    /// field and file.
    void require_no_meshes(const std::string& backend) const {
        if (!part_meshes.empty() || !environment_meshes.empty()) {
            const MeshRef& mesh = part_meshes.empty() ? environment_meshes[0] : part_meshes[0];
            detail::refuse(mesh.field + ".path", "'" + mesh.path + "'",
                           "cannot be used: the " + backend + " backend takes boxes only, no meshes");
        }
    }

    /// The driven body: the part as a solid box of its bounding extents
    /// (boxes and the vertices of its mesh pieces, in the part frame), plus
    /// the robot's apparent inertia.
    [[nodiscard]] RigidInertia driven_inertia(const std::vector<Vector3>& mesh_points = {}) const {
        Vector3 lo = Vector3::Constant(1e300), hi = Vector3::Constant(-1e300);
        for (const Box& b : part) {
            lo = lo.cwiseMin(b.pose.position - b.half_extents);
            hi = hi.cwiseMax(b.pose.position + b.half_extents);
        }
        for (const Vector3& p : mesh_points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        return driven_body(solid_box(part_mass_kg, hi - lo), apparent_inertia);
    }
};

namespace detail {

// Reads one JSON object: typed members, and at the end refuses members it
// did not read (a misspelt key is an error, not a silent default). Records
// the line of every field it reads under its dotted path.
class ObjectReader {
public:
    ObjectReader(const json::Value& value, std::string path, std::map<std::string, std::size_t>& lines,
                 const std::string& source)
        : value_(value), path_(std::move(path)), lines_(lines), source_(source) {
        if (!value.is_object()) fail(path_.empty() ? "scene_file" : path_, value, "must be an object");
    }

    [[nodiscard]] const json::Value* get(const std::string& key) {
        used_.push_back(key);
        const json::Value* v = value_.find(key);
        if (v != nullptr) lines_[field(key)] = v->line;
        return v;
    }

    void number(const std::string& key, double& out) {
        if (const json::Value* v = get(key)) {
            if (!v->is_number()) fail(field(key), *v, "must be a number");
            out = std::get<double>(v->data);
        }
    }

    /// A number left unset when the key is absent.
    void number(const std::string& key, std::optional<double>& out) {
        if (value_.find(key) == nullptr) return;
        double value = 0.0;
        number(key, value);
        out = value;
    }

    /// A whole number in [0, max]; larger ones are refused as written, before
    /// any conversion could wrap them.
    void count(const std::string& key, std::size_t& out, std::size_t max = 1'000'000'000'000) {
        if (const json::Value* v = get(key)) {
            const double d = v->is_number() ? std::get<double>(v->data) : -1.0;
            if (!(d >= 0.0) || d != std::floor(d)) fail(field(key), *v, "must be a whole number >= 0");
            if (d > static_cast<double>(max)) fail(field(key), *v, "must be at most " + std::to_string(max));
            out = static_cast<std::size_t>(d);
        }
    }

    /// One of `options`, given by its `to_string` name; `requirement` says which.
    template <class Enum, std::size_t K>
    void choice(const std::string& key, Enum& out, const std::array<Enum, K>& options, const std::string& requirement) {
        if (const json::Value* v = get(key)) {
            for (const Enum option : options)
                if (v->is_string() && std::get<std::string>(v->data) == to_string(option)) {
                    out = option;
                    return;
                }
            fail(field(key), *v, requirement);
        }
    }

    /// A whole number left unset when the key is absent.
    void count(const std::string& key, std::optional<std::size_t>& out, std::size_t max = 1'000'000'000'000) {
        if (value_.find(key) == nullptr) return;
        std::size_t value = 0;
        count(key, value, max);
        out = value;
    }

    void vector3(const std::string& key, Vector3& out) {
        if (const json::Value* v = get(key)) {
            const auto* a = std::get_if<json::Array>(&v->data);
            if (a == nullptr || a->size() != 3) fail(field(key), *v, "must be an array of 3 numbers");
            for (std::size_t i = 0; i < 3; ++i) {
                if (!(*a)[i].is_number()) fail(field(key) + "[" + std::to_string(i) + "]", (*a)[i], "must be a number");
                out[static_cast<Eigen::Index>(i)] = std::get<double>((*a)[i].data);
            }
        }
    }

    /// Bounds given as [min, max]; left unset when the key is absent.
    void interval(const std::string& key, std::optional<Bounds>& out) {
        if (const json::Value* v = get(key)) {
            const auto* a = std::get_if<json::Array>(&v->data);
            if (a == nullptr || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
                fail(field(key), *v, "must be an array [min, max] of 2 numbers");
            out = Bounds{std::get<double>((*a)[0].data), std::get<double>((*a)[1].data)};
        }
    }

    /// A pose from "position_m" and "rotation_rad" (a rotation vector).
    void pose(Pose& out) {
        vector3("position_m", out.position);
        Vector3 r = Vector3::Zero();
        vector3("rotation_rad", r);
        require_finite_entries(field("rotation_rad"), r);
        if (!std::isfinite(r.norm()))
            fail(field("rotation_rad"), *get("rotation_rad"), "is too large a rotation vector to be an angle");
        out.orientation = rotation_exp(r);
    }

    [[nodiscard]] ObjectReader object(const std::string& key, const json::Value& fallback) {
        const json::Value* v = get(key);
        return {v != nullptr ? *v : fallback, field(key), lines_, source_};
    }

    [[nodiscard]] std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

    /// The object's member names, in the file's order.
    [[nodiscard]] std::vector<std::string> keys() const {
        std::vector<std::string> names;
        for (const auto& [key, v] : std::get<json::Object>(value_.data)) names.push_back(key);
        return names;
    }

    void finish() const {
        for (const auto& [key, v] : std::get<json::Object>(value_.data))
            if (std::find(used_.begin(), used_.end(), key) == used_.end())
                fail(field(key.empty() ? "\"\"" : json::printable(key)), v, "is not a field of this object");
    }

    [[noreturn]] void fail(const std::string& field_name, const json::Value& v, const std::string& what) const {
        throw InvalidInput(field_name, "value " + v.describe() + " " + what + " (" + source_ + ":" +
                                           std::to_string(v.line) + ")");
    }

    /// A reader for a nested value (an array element) that shares the line table.
    [[nodiscard]] ObjectReader child(const json::Value& v, std::string path) const {
        return {v, std::move(path), lines_, source_};
    }

private:
    const json::Value& value_;
    std::string path_;
    std::map<std::string, std::size_t>& lines_;
    const std::string& source_;
    std::vector<std::string> used_;
};

inline std::vector<Box> read_boxes(ObjectReader& parent, const std::string& key) {
    std::vector<Box> boxes;
    const json::Value* v = parent.get(key);
    if (v == nullptr) return boxes;
    const auto* items = std::get_if<json::Array>(&v->data);
    if (items == nullptr) parent.fail(parent.field(key), *v, "must be an array of boxes");
    for (std::size_t i = 0; i < items->size(); ++i) {
        ObjectReader box = parent.child((*items)[i], parent.field(key) + "[" + std::to_string(i) + "]");
        Box b;
        box.vector3("half_extents", b.half_extents);
        box.pose(b.pose);
        box.finish();
        boxes.push_back(b);
    }
    return boxes;
}

inline std::vector<MeshRef> read_meshes(ObjectReader& parent, const std::string& key, const std::string& source) {
    std::vector<MeshRef> meshes;
    const json::Value* v = parent.get(key);
    if (v == nullptr) return meshes;
    const auto* items = std::get_if<json::Array>(&v->data);
    if (items == nullptr) parent.fail(parent.field(key), *v, "must be an array of meshes");
    for (std::size_t i = 0; i < items->size(); ++i) {
        MeshRef m;
        m.field = parent.field(key) + "[" + std::to_string(i) + "]";
        ObjectReader mesh = parent.child((*items)[i], m.field);
        const json::Value* path = mesh.get("path");
        if (path == nullptr || !path->is_string())
            mesh.fail(mesh.field("path"), path != nullptr ? *path : (*items)[i], "must be a file name (a string)");
        const std::filesystem::path file = std::get<std::string>(path->data);
        m.path = (file.is_relative() ? std::filesystem::path(source).parent_path() / file : file).string();
        mesh.number("scale", m.scale);
        if (!(m.scale > 0.0) || !std::isfinite(m.scale)) mesh.fail(mesh.field("scale"), *mesh.get("scale"), "must be > 0");
        mesh.pose(m.pose);
        mesh.choice("concave", m.concave, std::array{ConcavePolicy::decompose, ConcavePolicy::refuse},
                    "must be \"decompose\" or \"refuse\"");
        mesh.finish();
        meshes.push_back(std::move(m));
    }
    return meshes;
}

// Records the line of `value` and of everything in it under their dotted
// paths, so that `SceneFile::located` places an error found later in a
// section read by a backend.
inline void record_lines(const json::Value& value, const std::string& path, std::map<std::string, std::size_t>& lines) {
    lines[path] = value.line;
    if (const auto* object = std::get_if<json::Object>(&value.data))
        for (const auto& [key, v] : *object) record_lines(v, path + "." + key, lines);
    if (const auto* array = std::get_if<json::Array>(&value.data))
        for (std::size_t i = 0; i < array->size(); ++i)
            record_lines((*array)[i], path + "[" + std::to_string(i) + "]", lines);
}

// The members `contact` held before each backend had its own section, and
// where they are now: an old file is refused with the new name instead of
// being planned with a setting silently dropped.
inline const std::map<std::string, std::string>& moved_contact_members() {
    static const std::map<std::string, std::string> moved{
        {"margin_m", "contact.bullet.margin_m"},
        {"solver_iterations", "contact.bullet.solver_iterations"},
        {"part_facet_m", "contact.simbody.part_facet_m"},
        {"environment_facet_m", "contact.simbody.environment_facet_m"},
        {"elastic_modulus_Pa", "contact.simbody.elastic_modulus_Pa"},
        {"layer_thickness_m", "contact.simbody.layer_thickness_m"},
        {"dissipation_s_per_m", "contact.simbody.dissipation_s_per_m"},
        {"transition_speed_mps", "contact.simbody.transition_speed_mps"}};
    return moved;
}

}  // namespace detail

/// Reads a backend's own section `contact.<backend>` of `file`: `read` is
/// given an ObjectReader over it (over an empty object when the file has
/// none) and takes its members; a member it did not take is refused, naming
/// it, as everywhere in the file. For a backend's settings reader.
template <class Read>
void read_contact_section(const SceneFile& file, const std::string& backend, Read&& read) {
    static const json::Value none{json::Object{}, 0};
    const auto section = file.contact.sections.find(backend);
    std::map<std::string, std::size_t> lines;  // the file's were recorded when it was read
    detail::ObjectReader reader(section != file.contact.sections.end() ? section->second : none, "contact." + backend,
                                lines, file.source);
    read(reader);
    reader.finish();
}

/// Magnitudes of a robot cell. A scene value beyond them is a typo or a slip
/// of units (millimetres written as metres), refused by its field before an
/// engine meets it; docs/scene-files.md lists them.
namespace scene_limits {
inline constexpr double max_length_m = 10.0;            ///< positions, extents, radii, bounds
inline constexpr double min_half_extent_m = 1e-5;       ///< a box thinner than this is a slip
inline constexpr double min_part_mass_kg = 1e-6;
inline constexpr double max_part_mass_kg = 1000.0;
inline constexpr double max_apparent_mass_kg = 1e4;
inline constexpr double max_inertia_kgm2 = 1e3;
inline constexpr double max_time_step_s = 0.1;
inline constexpr double max_duration_s = 3600.0;        ///< segments, plans
inline constexpr double max_time_budget_s = 7 * 86400.0;
inline constexpr double max_speed_mps = 10.0;
inline constexpr double max_angular_speed_radps = 100.0;
inline constexpr double max_stiffness_N_per_m = 1e7;
inline constexpr double max_rotational_stiffness_Nm_per_rad = 1e5;
inline constexpr double max_damping_ratio = 100.0;
inline constexpr double max_force_N = 1e5;
inline constexpr double max_torque_Nm = 1e4;
inline constexpr double max_friction = 10.0;
inline constexpr double max_contact_stiffness_N_per_m = 1e9;  ///< contact_spread
inline constexpr double max_contact_damping_Ns_per_m = 1e7;
inline constexpr double max_time_rate_W = 1e6;
inline constexpr double max_cost_cells = 1e6;
inline constexpr double max_rotation_sigma_rad = 3.15;  ///< pi, rounded up (also a rotation press)
inline constexpr double max_noise_scale = 100.0;
/// B-EST's N: a tree node holds 128 bytes per particle, so 1000 particles
/// make a minute's tree of ~10^4 nodes take ~1.3 GB.
inline constexpr std::size_t max_particles = 1000;
inline constexpr std::size_t max_guide_nodes = 1'000'000;
}  // namespace scene_limits

namespace detail {

inline void require_magnitude_at_most(std::string_view field, double value, double max) {
    if (!(std::abs(value) <= max))
        refuse(field, describe(value), "is implausible for a robot cell: its magnitude must be at most " + describe(max));
}

inline void require_at_least(std::string_view field, double value, double min) {
    if (!(value >= min)) refuse(field, describe(value), "is implausible for a robot cell: must be at least " + describe(min));
}

template <class Derived>
void require_entries_at_most(const std::string& field, const Derived& v, double max) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        require_magnitude_at_most(field + "[" + std::to_string(i) + "]", v[i], max);
}

// The magnitudes of scene_limits, after the validity checks (so a value seen
// here is finite and of the right sign).
inline void require_plausible(const SceneFile& scene) {
    namespace lim = scene_limits;
    const AssemblyTask& task = scene.task;
    for (const auto* list : {&scene.part, &scene.environment})
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string box = (list == &scene.part ? "part.boxes[" : "environment.boxes[") + std::to_string(i) + "]";
            require_entries_at_most(box + ".half_extents", (*list)[i].half_extents, lim::max_length_m);
            for (int a = 0; a < 3; ++a)
                require_at_least(box + ".half_extents[" + std::to_string(a) + "]", (*list)[i].half_extents[a],
                                 lim::min_half_extent_m);
            require_entries_at_most(box + ".position_m", (*list)[i].pose.position, lim::max_length_m);
        }
    for (const auto* list : {&scene.part_meshes, &scene.environment_meshes})
        for (const MeshRef& mesh : *list) require_entries_at_most(mesh.field + ".position_m", mesh.pose.position, lim::max_length_m);
    require_at_least("part.mass_kg", scene.part_mass_kg, lim::min_part_mass_kg);
    struct Magnitude {
        const char* field;
        double value, max;
    };
    const Magnitude magnitudes[] = {
        {"part.mass_kg", scene.part_mass_kg, lim::max_part_mass_kg},
        {"apparent_inertia.mass_kg", scene.apparent_inertia.mass_kg, lim::max_apparent_mass_kg},
        {"apparent_inertia.inertia_kgm2", scene.apparent_inertia.inertia_kgm2, lim::max_inertia_kgm2},
        {"time_step_s", scene.time_step_s, lim::max_time_step_s},
        {"planner.time_step_s", scene.plan_time_step_s, lim::max_time_step_s},
        {"goal.radius_m", task.goal.radius_m, lim::max_length_m},
        {"goal.rotation_length_m", task.goal.rotation_length_m, lim::max_length_m},
        {"goal.approach_radius_m", task.goal.approach_radius_m, lim::max_length_m},
        {"goal.steer_press_rad", task.goal.steer_press_rad, lim::max_rotation_sigma_rad},
        {"goal.rest_speed_mps", task.goal.rest_speed_mps, lim::max_speed_mps},
        {"goal.rest_angular_speed_radps", task.goal.rest_angular_speed_radps, lim::max_angular_speed_radps},
        {"noise.translation_sigma_m", task.noise.translation_sigma_m, lim::max_length_m},
        {"noise.rotation_sigma_rad", task.noise.rotation_sigma_rad, lim::max_rotation_sigma_rad},
        {"planner.noise_scale", task.margins.noise_scale, lim::max_noise_scale},
        {"impedance.translational_stiffness_N_per_m", task.assembly.impedance.translational_stiffness_N_per_m, lim::max_stiffness_N_per_m},
        {"impedance.rotational_stiffness_Nm_per_rad", task.assembly.impedance.rotational_stiffness_Nm_per_rad, lim::max_rotational_stiffness_Nm_per_rad},
        {"impedance.damping_ratio", task.assembly.impedance.damping_ratio, lim::max_damping_ratio},
        {"limits.max_force_N", task.assembly.limits.max_force_N, lim::max_force_N},
        {"limits.max_torque_Nm", task.assembly.limits.max_torque_Nm, lim::max_torque_Nm},
        {"contact.friction", scene.contact.friction, lim::max_friction},
        {"sampler.max_linear_speed_mps", task.sampler.max_linear_speed_mps, lim::max_speed_mps},
        {"sampler.max_angular_speed_radps", task.sampler.max_angular_speed_radps, lim::max_angular_speed_radps},
        {"sampler.max_duration_s", task.sampler.max_duration_s, lim::max_duration_s},
        {"sampler.stop_duration_s", task.sampler.stop_duration_s, lim::max_duration_s},
        {"sampler.settle_duration_s", task.sampler.settle_duration_s, lim::max_duration_s},
        {"sampler.steer_rotation_length_m", task.sampler.steer_rotation_length_m, lim::max_length_m},
        {"cells.spread_m", task.planner.spread_cell, lim::max_length_m},
        {"planner.time_budget_s", scene.time_budget_s, lim::max_time_budget_s},
        {"planner.max_plan_duration_s", task.planner.max_plan_duration_s, lim::max_duration_s},
        {"planner.cost_cells", task.planner.cost_cells, lim::max_cost_cells},
        {"planner.time_rate_W", task.time_rate_W, lim::max_time_rate_W},
    };
    for (const Magnitude& m : magnitudes) require_magnitude_at_most(m.field, m.value, m.max);
    require_magnitude_at_most("cells.position_m", task.cell_position_m, lim::max_length_m);
    require_entries_at_most("start.position_m", task.start.position, lim::max_length_m);
    require_entries_at_most("goal.position_m", task.goal.goal.position, lim::max_length_m);
    for (int a = 0; a < 3; ++a) {
        const std::string axis = "[" + std::to_string(a) + "]";
        if (std::isfinite(task.assembly.bounds.min_position_m[a]))
            require_magnitude_at_most("bounds.min_position_m" + axis, task.assembly.bounds.min_position_m[a], lim::max_length_m);
        if (std::isfinite(task.assembly.bounds.max_position_m[a]))
            require_magnitude_at_most("bounds.max_position_m" + axis, task.assembly.bounds.max_position_m[a], lim::max_length_m);
    }
    const ContactSpread& spread = task.contact_spread;
    if (spread.friction) require_magnitude_at_most("contact_spread.friction.max", spread.friction->max, lim::max_friction);
    if (spread.stiffness_N_per_m)
        require_magnitude_at_most("contact_spread.stiffness_N_per_m.max", spread.stiffness_N_per_m->max,
                                  lim::max_contact_stiffness_N_per_m);
    if (spread.damping_Ns_per_m)
        require_magnitude_at_most("contact_spread.damping_Ns_per_m.max", spread.damping_Ns_per_m->max,
                                  lim::max_contact_damping_Ns_per_m);
}

// Gives `value` and everything in it the line `line`.
inline void place_at_line(json::Value& value, std::size_t line) {
    value.line = line;
    if (auto* array = std::get_if<json::Array>(&value.data))
        for (auto& v : *array) place_at_line(v, line);
    if (auto* object = std::get_if<json::Object>(&value.data))
        for (auto& [key, v] : *object) place_at_line(v, line);
}

}  // namespace detail

/// Replaces (or adds) the member at `path` (dotted, through objects) of a
/// scene-file document by `value` before it is read (`read_scene`); refuses a
/// path through a non-object, naming the path. The new value takes the line
/// of the object it goes into, so that an error in it points at that object
/// in the file.
inline void override_member(json::Value& doc, const std::string& path, json::Value value) {
    json::Value* at = &doc;
    std::string_view rest = path;
    while (true) {
        auto* object = std::get_if<json::Object>(&at->data);
        if (object == nullptr) throw InvalidInput(path, "'" + std::string(rest) + "' is not inside an object");
        const auto dot = rest.find('.');
        const std::string key(rest.substr(0, dot));
        auto member = std::find_if(object->begin(), object->end(), [&](const auto& m) { return m.first == key; });
        if (member == object->end()) {
            object->emplace_back(key, json::Value{json::Object{}, at->line});
            member = std::prev(object->end());
        }
        if (dot == std::string_view::npos) {
            detail::place_at_line(value, at->line);
            member->second = std::move(value);
            return;
        }
        at = &member->second;
        rest = rest.substr(dot + 1);
    }
}

/// What a backend cannot take of a scene that others can (a mesh, a rotated
/// box, a DoF projection), refused naming the member, its value and the rule.
using SceneRestriction = std::function<void(const SceneFile&)>;

/// Reads a scene from parsed JSON; `source` names the file in errors.
/// `restriction` (the backend's, e.g. analytic::require_supported) runs once
/// every field is valid and before the part is placed at its start and goal:
/// a scene breaking it is refused by the rule, not by what breaking it does
/// to the placement (a rotated wall overlapping the goal).
[[nodiscard]] inline SceneFile read_scene(const json::Value& doc, const std::string& source,
                                          const SceneRestriction& restriction = {}) {
    SceneFile scene;
    scene.source = source;
    std::map<std::string, std::size_t>& lines = scene.field_lines;
    AssemblyTask& task = scene.task;
    const json::Value empty{json::Object{}, 0};
    detail::ObjectReader root(doc, "", lines, source);
    if (const json::Value* name = root.get("name")) {
        if (!name->is_string()) root.fail("name", *name, "must be a string");
        task.name = std::get<std::string>(name->data);
    }
    root.choice("dof", task.dof,
                std::array{DofProjection::planar3, DofProjection::spatial5, DofProjection::spatial6},
                "must be one of \"3d\", \"5d\", \"6d\"");
    root.number("time_step_s", scene.time_step_s);

    auto part = root.object("part", empty);
    part.number("mass_kg", scene.part_mass_kg);
    scene.part = detail::read_boxes(part, "boxes");
    scene.part_meshes = detail::read_meshes(part, "meshes", source);
    part.finish();
    auto apparent = root.object("apparent_inertia", empty);
    apparent.number("mass_kg", scene.apparent_inertia.mass_kg);
    apparent.number("inertia_kgm2", scene.apparent_inertia.inertia_kgm2);
    apparent.finish();
    auto environment = root.object("environment", empty);
    scene.environment = detail::read_boxes(environment, "boxes");
    scene.environment_meshes = detail::read_meshes(environment, "meshes", source);
    environment.finish();

    auto start = root.object("start", empty);
    start.pose(task.start);
    start.finish();
    auto goal = root.object("goal", empty);
    goal.pose(task.goal.goal);
    goal.number("radius_m", task.goal.radius_m);
    goal.number("rotation_length_m", task.goal.rotation_length_m);
    goal.number("fraction", task.goal.fraction);
    goal.number("rest_speed_mps", task.goal.rest_speed_mps);
    goal.number("rest_angular_speed_radps", task.goal.rest_angular_speed_radps);
    goal.number("approach_radius_m", task.goal.approach_radius_m);
    goal.number("steer_press_m", task.goal.steer_press_m);
    goal.number("steer_press_rad", task.goal.steer_press_rad);
    goal.finish();
    auto noise = root.object("noise", empty);
    noise.number("translation_sigma_m", task.noise.translation_sigma_m);
    noise.number("rotation_sigma_rad", task.noise.rotation_sigma_rad);
    noise.finish();
    auto spread = root.object("contact_spread", empty);
    spread.interval("friction", task.contact_spread.friction);
    spread.interval("stiffness_N_per_m", task.contact_spread.stiffness_N_per_m);
    spread.interval("damping_Ns_per_m", task.contact_spread.damping_Ns_per_m);
    spread.finish();
    auto impedance = root.object("impedance", empty);
    impedance.number("translational_stiffness_N_per_m", task.assembly.impedance.translational_stiffness_N_per_m);
    impedance.number("rotational_stiffness_Nm_per_rad", task.assembly.impedance.rotational_stiffness_Nm_per_rad);
    impedance.number("damping_ratio", task.assembly.impedance.damping_ratio);
    impedance.finish();
    auto limits = root.object("limits", empty);
    limits.number("max_force_N", task.assembly.limits.max_force_N);
    limits.number("max_torque_Nm", task.assembly.limits.max_torque_Nm);
    limits.finish();
    auto bounds = root.object("bounds", empty);
    bounds.vector3("min_position_m", task.assembly.bounds.min_position_m);
    bounds.vector3("max_position_m", task.assembly.bounds.max_position_m);
    bounds.number("max_rotation_rad", task.assembly.bounds.max_rotation_rad);
    bounds.finish();
    auto contact = root.object("contact", empty);
    contact.number("friction", scene.contact.friction);
    for (const std::string& key : contact.keys()) {
        if (key == "friction") continue;
        const json::Value& member = *contact.get(key);
        if (const auto moved = detail::moved_contact_members().find(key); moved != detail::moved_contact_members().end())
            contact.fail(contact.field(key), member, "has moved to " + moved->second);
        if (!member.is_object())
            contact.fail(contact.field(key), member,
                         "is not a field of this object (a backend's own settings are an object, contact.<backend>)");
        detail::record_lines(member, contact.field(key), lines);
        scene.contact.sections.emplace(key, member);
    }
    contact.finish();
    auto sampler = root.object("sampler", empty);
    sampler.number("max_linear_speed_mps", task.sampler.max_linear_speed_mps);
    sampler.number("max_angular_speed_radps", task.sampler.max_angular_speed_radps);
    sampler.number("min_duration_s", task.sampler.min_duration_s);
    sampler.number("max_duration_s", task.sampler.max_duration_s);
    sampler.number("stop_probability", task.sampler.stop_probability);
    sampler.number("stop_duration_s", task.sampler.stop_duration_s);
    sampler.number("settle_duration_s", task.sampler.settle_duration_s);
    sampler.number("steer_rotation_length_m", task.sampler.steer_rotation_length_m);
    sampler.number("slide_probability", task.sampler.slide_probability);
    sampler.number("slide_press_m", task.sampler.slide_press_m);
    sampler.number("fine_probability", task.sampler.fine_probability);
    sampler.number("fine_scale", task.sampler.fine_scale);
    sampler.finish();
    auto cells = root.object("cells", empty);
    cells.number("position_m", task.cell_position_m);
    cells.number("rotation_rad", task.cell_rotation_rad);
    cells.number("spread_m", task.planner.spread_cell);
    cells.finish();
    try {
        require_positive("cells.position_m", task.cell_position_m);
        require_positive("cells.rotation_rad", task.cell_rotation_rad);
        require_non_negative("cells.spread_m", task.planner.spread_cell);
    } catch (const InvalidInput& e) {
        throw scene.located(e);
    }
    auto planner = root.object("planner", empty);
    planner.count("particles", scene.particles, scene_limits::max_particles);
    planner.number("time_budget_s", scene.time_budget_s);
    scene.plan_time_step_s = scene.time_step_s;
    planner.number("time_step_s", scene.plan_time_step_s);
    planner.number("min_surviving_fraction", task.planner.min_surviving_fraction);
    planner.number("max_plan_duration_s", task.planner.max_plan_duration_s);
    planner.number("cost_cells", task.planner.cost_cells);
    planner.number("goal_bias", task.planner.goal_bias);
    planner.number("goal_hold_s", task.planner.goal_hold_s);
    planner.count("guide_nodes", task.planner.guide_nodes, scene_limits::max_guide_nodes);
    planner.number("directed_share", task.planner.directed_share);
    planner.number("guard_force_N", task.planner.guard_force_N);
    planner.number("goal_steer_share", task.planner.goal_steer_share);
    planner.choice("belief_sampling", task.belief_sampling,
                   std::array{BeliefSampling::independent, BeliefSampling::stratified, BeliefSampling::polar},
                   "must be \"independent\", \"stratified\" or \"polar\"");
    planner.number("time_rate_W", task.time_rate_W);
    planner.number("wrench_fraction", task.margins.wrench_fraction);
    planner.number("noise_scale", task.margins.noise_scale);
    planner.number("goal_radius_fraction", task.margins.goal_radius_fraction);
    planner.finish();
    root.finish();

    // Physical validity, through the same checks the C++ structs make; the
    // error gets the file and line of the field it names.
    try {
        if (scene.part.empty() && scene.part_meshes.empty())
            detail::refuse("part.boxes", "[]", "must hold at least one box when part.meshes is empty");
        if (scene.environment.empty() && scene.environment_meshes.empty())
            detail::refuse("environment.boxes", "[]", "must hold at least one box when environment.meshes is empty");
        for (const auto* list : {&scene.part, &scene.environment})
            for (std::size_t i = 0; i < list->size(); ++i)
                for (int a = 0; a < 3; ++a)
                    require_positive((list == &scene.part ? "part.boxes[" : "environment.boxes[") + std::to_string(i) +
                                         "].half_extents",
                                     (*list)[i].half_extents[a]);
        require_positive("time_step_s", scene.time_step_s);
        require_positive("part.mass_kg", scene.part_mass_kg);
        scene.apparent_inertia.validate();
        require_non_negative("contact.friction", scene.contact.friction);
        require_nonzero_count("planner.particles", scene.particles);
        require_positive("planner.time_budget_s", scene.time_budget_s);
        require_finite_entries("start.position_m", task.start.position);
        require_finite_entries("goal.position_m", task.goal.goal.position);
        task.goal.validate();
        task.noise.validate();
        task.contact_spread.validate();
        task.assembly.validate();
        require_positive("planner.time_step_s", scene.plan_time_step_s);
        if (const double ratio = scene.plan_time_step_s / scene.time_step_s;
            ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
            detail::refuse("planner.time_step_s", detail::describe(scene.plan_time_step_s),
                           "must be a whole multiple of time_step_s = " + detail::describe(scene.time_step_s) +
                               ", so that plans can be executed at it");
        // Magnitudes before the step counts, so a huge duration is named, not the step.
        detail::require_plausible(scene);
        task.sampler.validate(scene.time_step_s, "time_step_s");
        task.sampler.validate(scene.plan_time_step_s, "planner.time_step_s");
        task.planner.validate();
        task.margins.validate();
        // What the margins make of the limits and the goal the planner uses (the
        // noise it draws with is bounded by the magnitudes).
        try {
            task.planning_assembly().limits.validate();
            task.planning_goal().validate();
        } catch (const InvalidInput& e) {
            throw InvalidInput(e.field(), e.message() + " once multiplied by its planning margin "
                                                        "(planner.wrench_fraction, planner.goal_radius_fraction)");
        }
        require_positive("planner.time_rate_W", task.time_rate_W);
        task.require_poses_within_bounds();
        if (restriction) restriction(scene);
        // The boxes alone, whatever engine the scene goes to (meshes: the
        // engine's own check when a planner is made).
        require_reachable_goal(part_overlap_depth(scene.part, task.goal.goal, scene.environment));
        if (const double depth = part_overlap_depth(scene.part, task.start, scene.environment); depth > 1e-6)
            detail::refuse("start.position_m", detail::describe(depth) + " m",
                           "of overlap: the start is in collision with the environment");
    } catch (const InvalidInput& e) {
        throw scene.located(e);
    }
    return scene;
}

[[nodiscard]] inline SceneFile load_scene_file(const std::string& path, const SceneRestriction& restriction = {}) {
    try {
        return read_scene(json::parse_file(path), path, restriction);
    } catch (const json::ParseError& e) {
        throw InvalidInput("scene_file", e.what());
    }
}

}  // namespace aobest
