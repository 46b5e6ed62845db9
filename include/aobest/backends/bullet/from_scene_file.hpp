#pragma once
// A Bullet scene from a scene file (io/scene_file.hpp).

#include "aobest/backends/bullet/bullet_engine.hpp"
#include "aobest/io/scene_file.hpp"

namespace aobest::bullet {

[[nodiscard]] inline BulletScene scene_from(const SceneFile& file) {
    BulletScene scene;
    scene.object = file.part;
    scene.inertia = file.driven_inertia();
    scene.environment = file.environment;
    scene.dof = file.task.dof;
    scene.time_step_s = file.time_step_s;
    scene.contact.margin_m = file.contact.margin_m;
    scene.contact.object_friction = file.contact.friction;  // Bullet multiplies: μ · 1
    scene.contact.environment_friction = 1.0;
    scene.contact.solver_iterations = file.contact.solver_iterations;
    return scene;
}

}  // namespace aobest::bullet
