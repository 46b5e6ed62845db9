#pragma once
// A one-line progress display on a terminal (stderr), silent otherwise.

#include "query.hpp"

#include <cstdio>
#include <string>
#include <unistd.h>

namespace aobest::bench {

class TerminalProgress {
public:
    TerminalProgress() : enabled_(isatty(STDERR_FILENO) != 0) {}

    [[nodiscard]] bool enabled() const noexcept { return enabled_; }

    /// A progress callback for query `index` of `total` with a label.
    [[nodiscard]] ProgressLine line(const std::string& label, std::size_t index, std::size_t total,
                                    std::size_t solved_so_far) const {
        if (!enabled_) return {};
        return [=](const Progress& p) {
            std::fprintf(stderr, "\r\033[K[%s] query %zu/%zu (solved %zu) | %6.1f s | %8zu it | %7zu nodes | best %s",
                         label.c_str(), index + 1, total, solved_so_far, p.elapsed_s, p.iterations, p.nodes,
                         std::isfinite(p.best_cost) ? std::to_string(p.best_cost).c_str() : "-");
            std::fflush(stderr);
        };
    }

    void clear() const {
        if (enabled_) std::fprintf(stderr, "\r\033[K");
    }

private:
    bool enabled_;
};

}  // namespace aobest::bench
