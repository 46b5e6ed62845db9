#pragma once
// TimedEngine<E>: a ContactEngine that wraps another and adds up the wall
// time its worlds spend in `step()`, so a benchmark can split planning time
// into physics and everything else (the planner overhead).

#include <aobest/assembly/contact_engine.hpp>

#include <atomic>
#include <chrono>
#include <memory>

namespace aobest::bench {

template <ContactEngine Engine>
class TimedEngine {
public:
    class World {
    public:
        World(typename Engine::world_type inner, std::shared_ptr<std::atomic<long long>> ns)
            : inner_(std::move(inner)), ns_(std::move(ns)) {}

        void reset_body(std::size_t k, const Pose& p, const Twist& t) { inner_.reset_body(k, p, t); }
        [[nodiscard]] Pose body_pose(std::size_t k) const { return inner_.body_pose(k); }
        [[nodiscard]] Twist body_twist(std::size_t k) const { return inner_.body_twist(k); }
        void apply_wrench(std::size_t k, const Wrench& w) { inner_.apply_wrench(k, w); }
        void set_enabled(std::size_t k, bool on) { inner_.set_enabled(k, on); }
        [[nodiscard]] double penetration_depth(std::size_t k) const { return inner_.penetration_depth(k); }
        void step() {
            const auto t0 = std::chrono::steady_clock::now();
            inner_.step();
            const auto t1 = std::chrono::steady_clock::now();
            ns_->fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count(),
                           std::memory_order_relaxed);
        }

    private:
        typename Engine::world_type inner_;
        std::shared_ptr<std::atomic<long long>> ns_;
    };
    using world_type = World;

    explicit TimedEngine(Engine engine)
        : engine_(std::move(engine)), ns_(std::make_shared<std::atomic<long long>>(0)) {}

    [[nodiscard]] World make_world(std::size_t bodies) const { return {engine_.make_world(bodies), ns_}; }
    [[nodiscard]] double time_step() const { return engine_.time_step(); }
    [[nodiscard]] RigidInertia body_inertia() const { return engine_.body_inertia(); }

    /// Seconds spent in `step()` by all worlds so far (summed over threads).
    [[nodiscard]] double step_seconds() const { return 1e-9 * static_cast<double>(ns_->load()); }
    void reset_clock() const { ns_->store(0); }

private:
    Engine engine_;
    std::shared_ptr<std::atomic<long long>> ns_;
};

}  // namespace aobest::bench
