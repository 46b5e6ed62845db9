#pragma once
// The floor engine's side of a scene file, as a backend's own
// from_scene_file.hpp and settings.hpp are: its section `contact.floor`
// (`stiffness_N_per_m`, `damping_Ns_per_m`), read, bounded and refused here
// with io's reader, and the engine's scene made from the file.

#include "floor_engine.hpp"

#include <aobest/errors.hpp>
#include <aobest/io/scene_file.hpp>

#include <optional>
#include <string>

namespace downstream {

struct FloorSettings {
    std::optional<double> stiffness_N_per_m;  ///< per corner, > 0; unset: FloorContact's
    std::optional<double> damping_Ns_per_m;   ///< per corner, >= 0; unset: FloorContact's

    void validate() const {
        namespace lim = aobest::scene_limits;
        if (stiffness_N_per_m) {
            aobest::require_positive("contact.floor.stiffness_N_per_m", *stiffness_N_per_m);
            aobest::detail::require_magnitude_at_most("contact.floor.stiffness_N_per_m", *stiffness_N_per_m,
                                                      lim::max_contact_stiffness_N_per_m);
        }
        if (damping_Ns_per_m) {
            aobest::require_non_negative("contact.floor.damping_Ns_per_m", *damping_Ns_per_m);
            aobest::detail::require_magnitude_at_most("contact.floor.damping_Ns_per_m", *damping_Ns_per_m,
                                                      lim::max_contact_damping_Ns_per_m);
        }
    }
};

[[nodiscard]] inline FloorSettings read_settings(const aobest::SceneFile& file) {
    FloorSettings settings;
    aobest::read_contact_section(file, "floor", [&](aobest::detail::ObjectReader& section) {
        section.number("stiffness_N_per_m", settings.stiffness_N_per_m);
        section.number("damping_Ns_per_m", settings.damping_Ns_per_m);
    });
    try {
        settings.validate();
    } catch (const aobest::InvalidInput& e) {
        throw file.located(e);
    }
    return settings;
}

/// The part: one axis-aligned box at its origin; the floor: the top face of
/// the one environment box; the DoF: "3d".
[[nodiscard]] inline FloorScene scene_from(const aobest::SceneFile& file) {
    using aobest::detail::refuse;
    if (file.task.dof != aobest::DofProjection::planar3)
        refuse("dof", std::string(to_string(file.task.dof)), "must be \"3d\" for the floor backend");
    file.require_no_meshes("floor");
    if (file.part.size() != 1 || !file.part[0].pose.position.isZero(0.0) ||
        aobest::rotation_log(file.part[0].pose.orientation).norm() != 0.0)
        refuse("part.boxes", std::to_string(file.part.size()) + " boxes",
               "must be one axis-aligned box at the part's origin for the floor backend");
    if (file.environment.size() != 1)
        refuse("environment.boxes", std::to_string(file.environment.size()) + " boxes",
               "must be one box, the floor, for the floor backend");
    const FloorSettings settings = read_settings(file);
    FloorScene scene;
    scene.half_width_m = file.part[0].half_extents.x();
    scene.half_height_m = file.part[0].half_extents.z();
    const aobest::Box& floor = file.environment[0];
    scene.floor_top_m = floor.pose.position.z() + floor.half_extents.z();
    scene.inertia = file.driven_inertia();
    scene.time_step_s = file.time_step_s;
    scene.contact.friction = file.contact.friction;
    if (settings.stiffness_N_per_m) scene.contact.stiffness_N_per_m = *settings.stiffness_N_per_m;
    if (settings.damping_Ns_per_m) scene.contact.damping_Ns_per_m = *settings.damping_Ns_per_m;
    return scene;
}

}  // namespace downstream
