#pragma once
// The processes a campaign runs on. Built with MPI (AOBEST_CAMPAIGN_WITH_MPI)
// and started under mpirun, every rank takes its share of the tasks and all of
// them learn every result; otherwise, or under a plain start, it is one process.
// Results travel as flat arrays of doubles (campaign.hpp packs them).

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

#ifdef AOBEST_CAMPAIGN_WITH_MPI
#include <mpi.h>
#endif

namespace aobest::bench {

class Cluster {
public:
    Cluster(int& argc, char**& argv) {
#ifdef AOBEST_CAMPAIGN_WITH_MPI
        MPI_Init(&argc, &argv);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
        // Ranks sharing this machine share its cores.
        MPI_Comm local;
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
        MPI_Comm_size(local, &local_size_);
        MPI_Comm_free(&local);
#else
        static_cast<void>(argc);
        static_cast<void>(argv);
#endif
    }
    Cluster(const Cluster&) = delete;
    Cluster& operator=(const Cluster&) = delete;
    ~Cluster() {
#ifdef AOBEST_CAMPAIGN_WITH_MPI
        MPI_Finalize();
#endif
    }

    [[nodiscard]] std::size_t rank() const noexcept { return static_cast<std::size_t>(rank_); }
    [[nodiscard]] std::size_t size() const noexcept { return static_cast<std::size_t>(size_); }
    [[nodiscard]] bool root() const noexcept { return rank_ == 0; }

    /// Worker threads for this rank: its machine's cores shared among the
    /// ranks running there (at least one).
    [[nodiscard]] std::size_t local_workers() const noexcept {
        const std::size_t cores = std::max<std::size_t>(1, std::thread::hardware_concurrency());
        return std::max<std::size_t>(1, cores / static_cast<std::size_t>(local_size_));
    }

    /// Every rank's array, concatenated in rank order, on every rank: after
    /// it all ranks know the same results and choose the same next tasks.
    [[nodiscard]] std::vector<double> all_gather(const std::vector<double>& mine) const {
#ifdef AOBEST_CAMPAIGN_WITH_MPI
        const int count = static_cast<int>(mine.size());
        std::vector<int> counts(size());
        MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
        std::vector<int> offsets(counts.size());
        int total = 0;
        for (std::size_t r = 0; r < counts.size(); ++r) {
            offsets[r] = total;
            total += counts[r];
        }
        std::vector<double> all(static_cast<std::size_t>(total));
        MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                       MPI_COMM_WORLD);
        return all;
#else
        return mine;
#endif
    }

    /// Ends every rank after an error on one, so none waits in all_gather().
    void abort(int code) const {
#ifdef AOBEST_CAMPAIGN_WITH_MPI
        if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
        static_cast<void>(code);
#endif
    }

    /// Whether this build can spread a campaign over MPI ranks.
    static constexpr bool with_mpi() {
#ifdef AOBEST_CAMPAIGN_WITH_MPI
        return true;
#else
        return false;
#endif
    }

private:
    int rank_ = 0;
    int size_ = 1;
    int local_size_ = 1;
};

}  // namespace aobest::bench
