#pragma once
// What the Simbody backend cannot take of a scene file, checked without
// Simbody: the tools refuse such a scene by its rule as they read it, in a
// build with or without the engine.

#include "aobest/io/scene_file.hpp"

#include <cstdio>
#include <string>
#include <utility>

namespace aobest::simbody {

/// What the Simbody backend cannot take of a scene (SceneRestriction):
/// meshes, a contact spread, and in a "3d" scene a start or goal turned about
/// another axis than y (its planar body turns about y only). Each refusal
/// names the member, its value and the rule.
inline void require_supported(const SceneFile& file) {
    file.require_no_meshes("Simbody");
    const ContactSpread& spread = file.task.contact_spread;
    if (!spread.empty()) {
        const auto& [member, given] = spread.friction            ? std::pair{"friction", *spread.friction}
                                      : spread.stiffness_N_per_m ? std::pair{"stiffness_N_per_m", *spread.stiffness_N_per_m}
                                                                 : std::pair{"damping_Ns_per_m", *spread.damping_Ns_per_m};
        detail::refuse(std::string("contact_spread.") + member,
                       "[" + detail::describe(given.min) + ", " + detail::describe(given.max) + "]",
                       "cannot be used: the Simbody backend gives every body the scene's contact (plan with "
                       "contact spread on the bullet or analytic backend)");
    }
    if (file.task.dof != DofProjection::planar3) return;
    for (const auto& [field, pose] : {std::pair{"start.rotation_rad", file.task.start},
                                      std::pair{"goal.rotation_rad", file.task.goal.goal}}) {
        const Vector3 r = rotation_log(pose.orientation);
        if (r.x() != 0.0 || r.z() != 0.0) {
            char written[96];
            std::snprintf(written, sizeof written, "[%.6g, %.6g, %.6g]", r.x(), r.y(), r.z());
            detail::refuse(field, written,
                           "cannot be used: in a \"3d\" scene the Simbody backend's body turns about y only, "
                           "rotation_rad [0, angle, 0]");
        }
    }
}

}  // namespace aobest::simbody
