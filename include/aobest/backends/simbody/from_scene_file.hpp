#pragma once
// A Simbody scene from a scene file (io/scene_file.hpp): boxes only; the
// file's friction, mesh densities and what it sets of the compliant contact,
// the defaults of `ContactParams` otherwise.

#include "aobest/backends/simbody/simbody_engine.hpp"
#include "aobest/io/scene_file.hpp"

namespace aobest::simbody {

[[nodiscard]] inline SimbodyScene scene_from(const SceneFile& file) {
    file.require_no_meshes("Simbody");
    if (!file.task.contact_spread.empty())
        detail::refuse("contact_spread", "given",
                       "cannot be used: the Simbody backend gives every body the scene's contact (plan with "
                       "contact spread on the bullet or analytic backend)");
    SimbodyScene scene;
    scene.object = file.part;
    scene.inertia = file.driven_inertia();
    scene.environment = file.environment;
    scene.dof = file.task.dof;
    scene.time_step_s = file.time_step_s;
    scene.contact.friction = file.contact.friction;
    scene.contact.object_facet_edge_m = file.contact.part_facet_m;
    scene.contact.environment_facet_edge_m = file.contact.environment_facet_m;
    const ContactSettings& c = file.contact;
    if (c.elastic_modulus_Pa) scene.contact.stiffness_Pa = *c.elastic_modulus_Pa;
    if (c.layer_thickness_m) scene.contact.layer_thickness_m = *c.layer_thickness_m;
    if (c.dissipation_s_per_m) scene.contact.dissipation_s_per_m = *c.dissipation_s_per_m;
    if (c.transition_speed_mps) scene.contact.transition_velocity_mps = *c.transition_speed_mps;
    return scene;
}

}  // namespace aobest::simbody
