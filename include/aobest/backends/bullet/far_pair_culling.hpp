#pragma once
// Bullet's narrow phase skipped for pairs that are far apart, with every
// body's result bit for bit what it was.
//
// At millimetre scale Bullet's broadphase pairs each body with every
// environment body (it grows AABBs by 2 cm), and its narrow phase runs the
// box-box test or GJK on every pair at every step: on a free particle-step
// all of them, for nothing. A pair's narrow phase adds no contact point when
// the two are farther apart than the manifold's contact breaking threshold
// (btManifoldResult::addContactPoint drops a point beyond it; the box-box
// test finds points only where the boxes overlap), and it changes nothing
// else when the pair's manifolds hold no point (their refresh has nothing
// to drop). Such a pair is skipped: its narrow phase would have left the
// world as it was. Whether it is skipped depends only on the body's own
// state, so the world's other bodies and the threads still change nothing.
// Bullet's island solver orders a body's manifolds by its partners' ids
// (`m_deterministicOverlappingPairs`), not by when they were made, so a
// manifold made a step later takes its place in the same order.
//
// "Far apart" is `box_gap_lower_bound` between the object's box in its own
// frame (its shape's local AABB with the margin) and the environment body's
// world AABB with the margin, above the threshold plus the collision
// margin, a slack for the narrow phase's own tolerance. A body's box is
// placed once a step, and a body far from the box around the whole
// environment is far from each of its bodies.

#include "aobest/backends/bullet/conversions.hpp"
#include "aobest/geometry/box_gap.hpp"
#include "aobest/geometry/pose.hpp"

#include <btBulletCollisionCommon.h>

#include <cstddef>
#include <vector>

namespace aobest::bullet {

/// What the narrow phase was asked to do since the world was made: the
/// body-environment pairs the broadphase handed it, step by step, and how
/// many of them were far enough apart to skip.
struct PairCounts {
    std::size_t pairs = 0;
    std::size_t culled = 0;
};

}  // namespace aobest::bullet

namespace aobest::bullet::internal {

class FarPairCullingDispatcher : public btCollisionDispatcher {
public:
    explicit FarPairCullingDispatcher(btCollisionConfiguration* configuration) : btCollisionDispatcher(configuration) {
        setNearCallback(&near_callback);
    }

    /// The moving bodies' shape (all bodies share it), how many there are
    /// (each carries its number as user index 2) and the slack; before the
    /// first step.
    void set_object(const btCollisionShape& shape, std::size_t bodies, double slack_m) {
        placed_.assign(bodies, PlacedBody{});
        object_shape_ = &shape;
        btVector3 low, high;
        shape.getAabb(btTransform::getIdentity(), low, high);
        object_center_ = from_bt(0.5 * (low + high));
        object_half_ = from_bt(0.5 * (high - low));
        slack_m_ = slack_m;
    }

    /// A static body of the environment, where it stays; its user index
    /// becomes its place in the list (the moving bodies keep Bullet's -1).
    void add_environment(btCollisionObject& body) {
        btVector3 low, high;
        body.getCollisionShape()->getAabb(body.getWorldTransform(), low, high);
        body.setUserIndex(static_cast<int>(environment_.size()));
        environment_.push_back({from_bt(0.5 * (low + high)), from_bt(0.5 * (high - low))});
        if (environment_.size() > 1) {
            low.setMin(to_bt(all_.center - all_.half));
            high.setMax(to_bt(all_.center + all_.half));
        }
        all_ = {from_bt(0.5 * (low + high)), from_bt(0.5 * (high - low))};
    }

    void set_enabled(bool enabled) noexcept { enabled_ = enabled; }
    [[nodiscard]] const PairCounts& counts() const noexcept { return counts_; }

    /// Before each step: the bodies have moved, and the threshold Bullet's
    /// manifolds take is read again (it is Bullet's global). With relative
    /// thresholds (Bullet's default) a manifold's is the smaller of its two
    /// shapes', so the object's bounds it.
    void begin_step() {
        ++step_;
        const double threshold = (getDispatcherFlags() & CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD)
                                     ? object_shape_->getContactBreakingThreshold(gContactBreakingThreshold)
                                     : gContactBreakingThreshold;
        far_m_ = threshold + slack_m_;
    }

private:
    struct AlignedBox {
        Vector3 center, half;
    };
    // A body's box where the step starts.
    struct PlacedBody {
        std::size_t step = 0;  // the step it was placed for; 0: never
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        Vector3 center = Vector3::Zero();
        bool far_from_all = false;
    };

    static void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
        auto& self = static_cast<FarPairCullingDispatcher&>(dispatcher);
        const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
        const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
        const btCollisionObject* environment = a->getUserIndex() >= 0 ? a : b;
        const btCollisionObject* body = environment == a ? b : a;
        ++self.counts_.pairs;
        if (self.enabled_ && environment->getUserIndex() >= 0 && body->getUserIndex() < 0 &&
            !self.holds_points(pair) && self.far_apart(*body, environment->getUserIndex())) {
            ++self.counts_.culled;
            return;
        }
        defaultNearCallback(pair, dispatcher, info);
    }

    bool holds_points(const btBroadphasePair& pair) {
        if (pair.m_algorithm == nullptr) return false;
        manifolds_.resize(0);
        pair.m_algorithm->getAllContactManifolds(manifolds_);
        for (int m = 0; m < manifolds_.size(); ++m)
            if (manifolds_[m]->getNumContacts() > 0) return true;
        return false;
    }

    bool far_apart(const btCollisionObject& body, int environment) {
        PlacedBody& placed = placed_[static_cast<std::size_t>(body.getUserIndex2())];
        if (placed.step != step_) {
            const btTransform& pose = body.getWorldTransform();
            const btMatrix3x3& basis = pose.getBasis();
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) placed.rotation(r, c) = basis[r][c];
            placed.center = from_bt(pose.getOrigin()) + placed.rotation * object_center_;
            placed.far_from_all = gap(placed, all_) > far_m_;
            placed.step = step_;
        }
        return placed.far_from_all || gap(placed, environment_[static_cast<std::size_t>(environment)]) > far_m_;
    }

    double gap(const PlacedBody& placed, const AlignedBox& fixed) const {
        return box_gap_lower_bound(placed.rotation, placed.center, object_half_, fixed.center, fixed.half);
    }

    const btCollisionShape* object_shape_ = nullptr;
    Vector3 object_center_ = Vector3::Zero(), object_half_ = Vector3::Zero();
    std::vector<AlignedBox> environment_;
    AlignedBox all_;  // around every environment body
    std::vector<PlacedBody> placed_;
    std::size_t step_ = 0;
    double slack_m_ = 0.0, far_m_ = 0.0;
    bool enabled_ = true;
    PairCounts counts_;
    btManifoldArray manifolds_;  // scratch of `holds_points`; a world is one thread's
};

}  // namespace aobest::bullet::internal
