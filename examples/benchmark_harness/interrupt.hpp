#pragma once
// Ctrl-C as a request to stop: after `stop_on_interrupt()`, SIGINT and
// SIGTERM set `interrupt_requested`, which every query's Termination polls
// once per expansion; the tool then writes nothing and exits with 130. A
// second signal ends the process at once (the handler is reset after one).

#include <atomic>
#include <csignal>

namespace aobest::bench {

inline std::atomic<bool> interrupt_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

/// The exit status of a tool stopped by a signal, as a shell reports SIGINT.
inline constexpr int interrupted_exit_status = 130;

extern "C" inline void request_interrupt(int) { interrupt_requested.store(true, std::memory_order_relaxed); }

inline void stop_on_interrupt() {
    struct sigaction action {};
    action.sa_handler = request_interrupt;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

}  // namespace aobest::bench
