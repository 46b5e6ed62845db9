#pragma once
// SpringWork: the immediate cost of the paper (Sec. V). Models
// `CostFunction<SpringWork, ImpedanceSample>`.
//
//   ℓ(p_i) = -½ (1 - sgn(h_iᵀ ẋ_i)) h_iᵀ ẋ_i = max(0, -h_iᵀ ẋ_i)
//
// with h_i the impedance wrench of Eq. 1 / Eq. 6, h = K_P (x - x_d) + K_D (ẋ - ẋ_d),
// and ẋ_i the twist of the frame it acts on. Sign convention: the controller
// applies -h to the object, so -hᵀẋ is the power the impedance delivers to
// the object's motion; ℓ counts it when positive, which the paper calls the
// work spent stretching the spring. Force times velocity and torque times
// angular velocity are both watts, so no weighting of rotation against
// translation is needed.
//
// `time_rate_W` is the floor l_min > 0 that AO-x requires (Hauser & Zhou):
// a constant cost per second of trajectory, added once per belief (not per
// particle). Units: J/s.

#include "aobest/assembly/impedance.hpp"
#include "aobest/errors.hpp"

#include <algorithm>

namespace aobest {

class SpringWork {
public:
    explicit SpringWork(double time_rate_W = 0.01) : time_rate_W_(time_rate_W) {
        require_positive("cost.time_rate_W", time_rate_W);
    }

    [[nodiscard]] double particle_rate(const ImpedanceSample& s) const noexcept {
        return std::max(0.0, -s.wrench.dot(s.frame_twist));
    }

    [[nodiscard]] double time_rate() const noexcept { return time_rate_W_; }

private:
    double time_rate_W_;
};

}  // namespace aobest
