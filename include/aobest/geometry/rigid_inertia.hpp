#pragma once
// The inertia of a rigid body in its principal frame at its centre of mass:
// what a `ContactEngine` drives (assembly/contact_engine.hpp).

#include "aobest/errors.hpp"
#include "aobest/geometry/pose.hpp"

#include <string>

namespace aobest {

struct RigidInertia {
    double mass_kg = 1.0;
    Vector3 principal_inertia_kgm2 = Vector3::Ones();

    /// Refuses a mass or a principal inertia that is not > 0, under `field`.
    void validate(const std::string& field) const {
        require_positive(field + ".mass_kg", mass_kg);
        for (int a = 0; a < 3; ++a)
            require_positive(field + ".principal_inertia_kgm2[" + std::to_string(a) + "]",
                             principal_inertia_kgm2[a]);
    }
};

}  // namespace aobest
