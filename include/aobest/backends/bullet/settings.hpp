#pragma once
// The Bullet backend's own settings in a scene file, its section
// `contact.bullet` (docs/scene-files.md): read and bounded here, with io's
// reader, so that io/ knows no backend. A member left out keeps the default
// of `ContactParams` (bullet_engine.hpp). Needs no Bullet: a tool checks the
// section even where the backend was not built.

#include "aobest/backends/bullet/environment_mesh.hpp"
#include "aobest/errors.hpp"
#include "aobest/io/scene_file.hpp"

#include <array>
#include <cstddef>
#include <optional>

namespace aobest::bullet {

struct BulletSettings {
    std::optional<double> margin_m;                ///< collision margin, > 0
    std::optional<std::size_t> solver_iterations;  ///< constraint solver iterations, >= 1
    /// The environment's mesh files as convex pieces (the default) or triangle meshes.
    EnvironmentMesh environment_mesh = EnvironmentMesh::pieces;

    /// More iterations than this is a slip (a count typed for a tolerance).
    static constexpr std::size_t max_solver_iterations = 10000;

    /// Sign and magnitude (scene_limits), naming the member.
    void validate() const {
        if (margin_m) {
            require_positive("contact.bullet.margin_m", *margin_m);
            detail::require_magnitude_at_most("contact.bullet.margin_m", *margin_m, scene_limits::max_length_m);
        }
        if (solver_iterations) require_nonzero_count("contact.bullet.solver_iterations", *solver_iterations);
    }
};

/// The section `contact.bullet` of `file`, checked; errors name the member
/// and give the file and line.
[[nodiscard]] inline BulletSettings read_settings(const SceneFile& file) {
    BulletSettings settings;
    read_contact_section(file, "bullet", [&](detail::ObjectReader& section) {
        section.number("margin_m", settings.margin_m);
        section.count("solver_iterations", settings.solver_iterations, BulletSettings::max_solver_iterations);
        section.choice("environment_mesh", settings.environment_mesh,
                       std::array{EnvironmentMesh::pieces, EnvironmentMesh::triangles},
                       "must be \"pieces\" or \"triangles\"");
    });
    try {
        settings.validate();
    } catch (const InvalidInput& e) {
        throw file.located(e);
    }
    return settings;
}

}  // namespace aobest::bullet
