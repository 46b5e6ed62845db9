#pragma once
// The most threads one pool may have: far above the cores of any machine
// that plans, low enough that a mistyped count (100000) is refused by name
// instead of exhausting the process's threads.

#include "aobest/errors.hpp"

#include <cstddef>
#include <string>

namespace aobest {

inline constexpr std::size_t max_threads = 256;

/// Refuses, naming `field`, a thread count of 0 or above `max_threads`.
inline void require_thread_count(const std::string& field, std::size_t threads) {
    require_nonzero_count(field, threads);
    if (threads > max_threads)
        detail::refuse(field, std::to_string(threads), "must be at most " + std::to_string(max_threads));
}

}  // namespace aobest
