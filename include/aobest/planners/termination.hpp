#pragma once
// Termination predicate and anytime progress reporting ("withinTimeBudget" of
// Algorithms 1 and 2). A planner polls `reached(iterations)` once per
// iteration and calls `report` so a throttled progress callback can show the
// search on a terminal. The wall clock starts when the object is made.

#include "aobest/errors.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>

namespace aobest {

/// One anytime progress sample (also the record of AO-x's cost history).
struct Progress {
    double elapsed_s = 0.0;
    std::size_t iterations = 0;
    std::size_t nodes = 0;
    double best_cost = std::numeric_limits<double>::infinity();
};

class Termination {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::size_t unlimited_iterations = std::numeric_limits<std::size_t>::max();

    /// Stops after `seconds` of wall time or `max_iterations` expansions,
    /// whichever comes first. Either may be unlimited, not both.
    explicit Termination(double seconds, std::size_t max_iterations = unlimited_iterations)
        : start_(Clock::now()), max_iterations_(max_iterations) {
        if (!(seconds > 0.0))  // also refuses NaN
            detail::refuse("time_budget_s", detail::describe(seconds), "must be > 0");
        require_nonzero_count("max_iterations", max_iterations);
        if (seconds == std::numeric_limits<double>::infinity() && max_iterations == unlimited_iterations)
            detail::refuse("time_budget_s", "inf", "needs a finite iteration budget beside it");
        seconds_ = seconds;
    }

    [[nodiscard]] static Termination after_seconds(double seconds) { return Termination(seconds); }
    [[nodiscard]] static Termination after_iterations(std::size_t n) {
        return Termination(std::numeric_limits<double>::infinity(), n);
    }

    /// Calls `callback` at most once per `period_s` from `report`, and at
    /// every change of the best cost.
    void on_progress(std::function<void(const Progress&)> callback, double period_s = 0.25) {
        require_non_negative("progress_period_s", period_s);
        callback_ = std::move(callback);
        period_s_ = period_s;
    }

    /// Also stops as soon as `flag` is set (by another thread, or a signal
    /// handler: a lock-free atomic store is async-signal-safe). A planner
    /// polls it once per expansion, so a cancel takes effect within one.
    void stop_when(const std::atomic<bool>& flag) { cancel_ = &flag; }

    [[nodiscard]] bool reached(std::size_t iterations) const {
        return iterations >= max_iterations_ || elapsed_s() >= seconds_ ||
               (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed));
    }

    [[nodiscard]] double elapsed_s() const {
        return std::chrono::duration<double>(Clock::now() - start_).count();
    }

    void set_best_cost(double cost, std::size_t iterations, std::size_t nodes) {
        best_cost_ = cost;
        emit(iterations, nodes);
    }

    [[nodiscard]] double best_cost() const noexcept { return best_cost_; }

    void report(std::size_t iterations, std::size_t nodes) {
        if (!callback_) return;
        const double now = elapsed_s();
        if (now - last_report_s_ < period_s_) return;
        emit(iterations, nodes);
    }

private:
    void emit(std::size_t iterations, std::size_t nodes) {
        if (!callback_) return;
        last_report_s_ = elapsed_s();
        callback_(Progress{last_report_s_, iterations, nodes, best_cost_});
    }

    Clock::time_point start_;
    double seconds_ = 0.0;
    std::size_t max_iterations_;
    const std::atomic<bool>* cancel_ = nullptr;
    std::function<void(const Progress&)> callback_;
    double period_s_ = 0.25;
    double last_report_s_ = -std::numeric_limits<double>::infinity();
    double best_cost_ = std::numeric_limits<double>::infinity();
};

}  // namespace aobest
