#pragma once
// What a particle is, as opposed to where it is: the hypothesis it stands
// for, fixed along the whole trajectory. The grasp error E_i (paper, Sec. V)
// and, with model uncertainty, the particle's own contact parameters: the
// robot's world differs from the planner's engine in friction and contact
// compliance as well as in the grasp, and a plan made over particles that
// differ in them must work across them.
//
// A belief's traits are one table shared by every belief that descends from
// the same start (particle_belief.hpp): a tree stores each grasp once, not
// once per node.

#include "aobest/geometry/pose.hpp"

#include <optional>

namespace aobest {

/// A particle's own contact parameters. An unset one is the scene's.
struct ContactMaterial {
    std::optional<double> friction;           ///< Coulomb coefficient between part and environment, >= 0
    std::optional<double> stiffness_N_per_m;  ///< contact stiffness (engines with compliant contact), > 0
    std::optional<double> damping_Ns_per_m;   ///< contact damping, >= 0; set together with the stiffness

    [[nodiscard]] bool nominal() const noexcept { return !friction && !stiffness_N_per_m && !damping_Ns_per_m; }
};

struct ParticleTraits {
    Pose grasp_error;          ///< E_i: true object pose in the nominal object frame
    ContactMaterial material;  ///< the particle's contact parameters
};

}  // namespace aobest
