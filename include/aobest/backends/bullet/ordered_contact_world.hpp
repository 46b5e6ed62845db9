#pragma once
// A Bullet world that solves each body's contacts in an order fixed by that
// body's own contacts, so that a body's result does not depend on the other
// bodies in its world (the `ContactEngine` contract) for parts made of
// several boxes or pieces too.
//
// Bullet's sequential-impulse solver visits contact manifolds in order, and
// the order changes the result's last bits. Bullet sorts the manifolds by
// island and by the two bodies' broadphase ids (`m_deterministicOverlappingPairs`),
// which is enough when a body has one manifold per environment body. A
// compound part has one per child touching an environment body: those tie,
// and Bullet's quicksort leaves tied manifolds in an order that depends on
// where they sit in the dispatcher, i.e. on when every body's manifolds, in
// the whole world, were made and released (measured: Rail-3D's B-EST tree
// differed between one thread and two). Here the manifolds that hold points
// are ordered by (body, environment body, child of the part): a total order,
// the same as Bullet's wherever Bullet's had no ties. Empty manifolds add no
// constraint and are left out; every dynamic body goes to the solver in one
// group, as Bullet's batching of islands does (bodies in different islands
// share no constraint, so grouping does not change their results).
// No joints: the assembly model has none.

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <tuple>
#include <vector>

namespace aobest::bullet::internal {

/// Where a manifold holding points stands in the solver's order: the moving
/// body, the environment body (its user index, its place in the
/// environment), the child of a compound part its points are on (-1 for a
/// part of one shape). Environment bodies carry user indices >= 0, moving
/// bodies -1.
inline std::tuple<int, int, int> manifold_order(const btPersistentManifold& manifold) {
    const bool body_first = manifold.getBody0()->getUserIndex() < 0;
    const btCollisionObject* body = body_first ? manifold.getBody0() : manifold.getBody1();
    const btCollisionObject* environment = body_first ? manifold.getBody1() : manifold.getBody0();
    const btManifoldPoint& point = manifold.getContactPoint(0);
    return {body->getBroadphaseHandle()->m_uniqueId, environment->getUserIndex(),
            body_first ? point.m_index0 : point.m_index1};
}

/// The solver's order of two manifolds holding points.
inline bool solved_before(const btPersistentManifold* a, const btPersistentManifold* b) {
    return manifold_order(*a) < manifold_order(*b);
}

class OrderedContactWorld : public btDiscreteDynamicsWorld {
public:
    using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

protected:
    void solveConstraints(btContactSolverInfo& info) override {
        btDispatcher& dispatcher = *getDispatcher();
        manifolds_.clear();
        for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
            btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
            if (manifold->getNumContacts() > 0 && dispatcher.needsResponse(manifold->getBody0(), manifold->getBody1()))
                manifolds_.push_back(manifold);
        }
        std::sort(manifolds_.begin(), manifolds_.end(), solved_before);
        bodies_.clear();
        for (int i = 0; i < getNumCollisionObjects(); ++i)
            if (btCollisionObject* object = getCollisionObjectArray()[i]; !object->isStaticOrKinematicObject())
                bodies_.push_back(object);
        m_constraintSolver->prepareSolve(static_cast<int>(bodies_.size()), static_cast<int>(manifolds_.size()));
        m_constraintSolver->solveGroup(bodies_.data(), static_cast<int>(bodies_.size()), manifolds_.data(),
                                       static_cast<int>(manifolds_.size()), nullptr, 0, info, getDebugDrawer(),
                                       &dispatcher);
        m_constraintSolver->allSolved(info, getDebugDrawer());
    }

private:
    std::vector<btPersistentManifold*> manifolds_;
    std::vector<btCollisionObject*> bodies_;
};

}  // namespace aobest::bullet::internal
