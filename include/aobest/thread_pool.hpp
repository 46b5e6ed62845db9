#pragma once
// A small fork-join pool: `run(tasks, f)` calls f(0) … f(tasks-1), spread over
// the pool's threads and the caller, and returns when all are done. Tasks
// must be independent; which thread runs which task is unspecified, so a
// task's result must depend on its index only (this is what keeps parallel
// propagation deterministic).
//
// Public because planners and dynamics share one: a planner owns the pool of
// the process and hands it to the workspace of a lone expansion
// (`PoolDynamics`, concepts/dynamics_backend.hpp), so that the levels of
// parallelism never nest.

#include "aobest/detail/thread_limit.hpp"
#include "aobest/errors.hpp"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace aobest {

class ThreadPool {
public:
    /// `threads` counts the caller: 1 runs everything on the calling thread.
    /// Refuses more than `max_threads`, and a count the system cannot start
    /// (after stopping the threads it did start).
    explicit ThreadPool(std::size_t threads) {
        require_thread_count("threads", threads);
        const std::size_t extra = threads - 1;
        workers_.reserve(extra);
        try {
            for (std::size_t i = 0; i < extra; ++i) workers_.emplace_back([this] { work(); });
        } catch (const std::system_error& e) {
            stop();
            detail::refuse("threads", std::to_string(threads),
                           "could not be started (" + std::to_string(workers_.size() + 1) + " were): " + e.what());
        }
    }

    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    ~ThreadPool() { stop(); }

    [[nodiscard]] std::size_t size() const noexcept { return workers_.size() + 1; }

    template <class F>
    void run(std::size_t tasks, F&& f) {
        if (tasks == 0) return;
        if (workers_.empty() || tasks == 1) {
            for (std::size_t t = 0; t < tasks; ++t) f(t);
            return;
        }
        {
            const std::lock_guard lock(mutex_);
            job_ = std::ref(f);
            tasks_ = tasks;
            next_ = 0;
            unfinished_ = tasks;
            error_ = nullptr;
            ++generation_;
        }
        wake_.notify_all();
        drain();
        std::unique_lock lock(mutex_);
        done_.wait(lock, [this] { return unfinished_ == 0; });
        job_ = nullptr;
        if (error_) std::rethrow_exception(error_);
    }

private:
    // Takes tasks until none is left; shared by workers and the caller.
    void drain() {
        for (;;) {
            std::size_t task = 0;
            {
                const std::lock_guard lock(mutex_);
                if (next_ >= tasks_) return;
                task = next_++;
            }
            try {
                job_(task);
            } catch (...) {
                const std::lock_guard lock(mutex_);
                if (!error_) error_ = std::current_exception();
            }
            const std::lock_guard lock(mutex_);
            if (--unfinished_ == 0) done_.notify_all();
        }
    }

    void work() {
        std::size_t seen = 0;
        for (;;) {
            {
                std::unique_lock lock(mutex_);
                wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
                if (stopping_) return;
                seen = generation_;
            }
            drain();
        }
    }

    void stop() {
        {
            const std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        for (auto& w : workers_) w.join();
    }

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    std::function<void(std::size_t)> job_;
    std::size_t tasks_ = 0;
    std::size_t next_ = 0;
    std::size_t unfinished_ = 0;
    std::size_t generation_ = 0;
    bool stopping_ = false;
    std::exception_ptr error_;
};

}  // namespace aobest
