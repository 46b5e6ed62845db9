#pragma once
// The paper's experiments as campaigns: lists of planning jobs (one query
// each: scene, planner, particles, budget, seed, and the rollouts that
// evaluate its plan), run over local worker threads and MPI ranks.
//
// Job j plans with seed derive(base seed, j), so a job gives the same tree
// whichever rank or thread runs it (under an iteration budget, the same
// plan; under a wall-clock budget, as much as the machine allows).

#include "cli.hpp"
#include "cluster.hpp"
#include "query.hpp"
#include "scenes.hpp"
#include "statistics.hpp"

#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace aobest::bench {

/// Rollouts of a job's plan on one backend.
struct EvaluationSpec {
    std::string backend;
    std::size_t rollouts = 0;
    [[nodiscard]] std::string name() const { return backend + "-" + std::to_string(rollouts); }
};

/// One line of a figure or table: every job of a group shares these settings.
struct GroupSpec {
    std::string scene;
    PlannerKind planner = PlannerKind::best;
    std::size_t particles = 10;
    std::size_t queries = 1;
    std::vector<EvaluationSpec> evaluations;
    [[nodiscard]] std::size_t planning_particles() const {
        return planner == PlannerKind::est ? std::size_t{1} : particles;
    }
    [[nodiscard]] std::string label() const {
        return scene + " " + to_string(planner) + " N=" + std::to_string(planning_particles());
    }
};

struct CampaignSpec {
    std::string name;
    std::string backend = "bullet";
    double time_s = 60.0;
    std::size_t iterations = 0;  ///< per query, 0 = time only
    std::uint64_t seed = 1;
    std::vector<GroupSpec> groups;
};

struct JobResult {
    std::size_t group = 0;
    std::size_t query = 0;
    QueryRecord record;
    std::vector<SuccessCount> evaluations;  ///< one per the group's EvaluationSpec
};

/// The jobs of a campaign in a fixed order: group by group, query by query.
struct JobIndex {
    std::size_t group = 0;
    std::size_t query = 0;
};

[[nodiscard]] inline std::vector<JobIndex> jobs_of(const CampaignSpec& campaign) {
    std::vector<JobIndex> jobs;
    for (std::size_t g = 0; g < campaign.groups.size(); ++g)
        for (std::size_t q = 0; q < campaign.groups[g].queries; ++q) jobs.push_back({g, q});
    return jobs;
}

[[nodiscard]] inline std::uint64_t job_seed(const CampaignSpec& campaign, std::size_t job) {
    return Rng::derive_seed(campaign.seed, job);
}

// ---- results as flat arrays of doubles (every count is exact below 2^53) ----

inline void pack(const JobResult& r, std::size_t job, std::vector<double>& out) {
    const auto& q = r.record;
    out.push_back(static_cast<double>(job));
    out.push_back(q.solved ? 1.0 : 0.0);
    out.push_back(q.time_to_first_s);
    out.push_back(q.cost);
    out.push_back(static_cast<double>(q.iterations));
    out.push_back(static_cast<double>(q.nodes));
    out.push_back(q.plan_duration_s);
    out.push_back(static_cast<double>(q.controls.size()));
    out.push_back(static_cast<double>(q.cost_history.size()));
    for (const auto& [t, c] : q.cost_history) {
        out.push_back(t);
        out.push_back(c);
    }
    out.push_back(static_cast<double>(r.evaluations.size()));
    for (const auto& e : r.evaluations) {
        out.push_back(static_cast<double>(e.successes));
        out.push_back(static_cast<double>(e.trials));
    }
}

/// Reads back what pack() wrote, job after job, into `results[job]`.
inline void unpack(const std::vector<double>& in, const CampaignSpec& campaign, const std::vector<JobIndex>& jobs,
                   std::vector<JobResult>& results) {
    std::size_t i = 0;
    const auto next = [&] { return in.at(i++); };
    const auto count = [&] { return static_cast<std::size_t>(next()); };
    while (i < in.size()) {
        const std::size_t job = count();
        JobResult& r = results.at(job);
        r.group = jobs.at(job).group;
        r.query = jobs.at(job).query;
        r.record.seed = job_seed(campaign, job);
        r.record.solved = next() != 0.0;
        r.record.time_to_first_s = next();
        r.record.cost = next();
        r.record.iterations = count();
        r.record.nodes = count();
        r.record.plan_duration_s = next();
        r.record.controls.resize(count());
        r.record.cost_history.resize(count());
        for (auto& [t, c] : r.record.cost_history) {
            t = next();
            c = next();
        }
        r.evaluations.resize(count());
        for (auto& e : r.evaluations) {
            e.successes = count();
            e.trials = count();
        }
    }
}

/// Runs this rank's share of the campaign (job j on rank j mod size) on
/// `workers` threads, and returns every job's result on rank 0 (empty
/// elsewhere). `report` is called after each job, from the worker thread.
template <class Report>
[[nodiscard]] std::vector<JobResult> run_campaign(const CampaignSpec& campaign, const Cluster& cluster,
                                                  std::size_t workers, Report report) {
    const std::vector<JobIndex> jobs = jobs_of(campaign);
    std::vector<std::size_t> mine;
    for (std::size_t j = cluster.rank(); j < jobs.size(); j += cluster.size()) mine.push_back(j);

    std::atomic<std::size_t> next{0};
    std::mutex done_mutex;
    std::vector<double> packed;
    const auto work = [&] {
        // Each worker builds its own runners: no engine is shared between threads.
        std::map<std::pair<std::string, std::string>, SceneRunner> runners;
        const auto runner_for = [&](const std::string& scene, const std::string& backend) -> SceneRunner& {
            const auto key = std::pair{scene, backend};
            if (auto it = runners.find(key); it != runners.end()) return it->second;
            auto made = find_scene(scene, backend, 1);
            if (!made) throw UsageError("campaign " + campaign.name + ": no scene '" + scene + "' on backend '" + backend + "'");
            return runners.emplace(key, std::move(*made)).first->second;
        };
        for (std::size_t k = next++; k < mine.size(); k = next++) {
            const std::size_t job = mine[k];
            const GroupSpec& group = campaign.groups[jobs[job].group];
            QueryOptions options;
            options.planner = group.planner;
            options.particles = group.particles;
            options.time_s = campaign.time_s;
            options.iterations = campaign.iterations;
            options.rollouts = 0;
            const std::uint64_t seed = job_seed(campaign, job);
            JobResult result;
            result.group = jobs[job].group;
            result.query = jobs[job].query;
            result.record = runner_for(group.scene, campaign.backend).run(options, seed, {});
            for (std::size_t e = 0; e < group.evaluations.size() && result.record.solved; ++e) {
                const EvaluationSpec& spec = group.evaluations[e];
                const EvaluationResult rollouts =
                    runner_for(group.scene, spec.backend)
                        .evaluate(result.record.controls, spec.rollouts, Rng::derive_seed(seed, 0xE7A1 + e));
                result.evaluations.push_back({rollouts.successes, rollouts.rollouts});
            }
            const std::lock_guard lock(done_mutex);
            pack(result, job, packed);
            report(group, result);
        }
    };
    // A worker's error stops the others after their current job and is
    // rethrown here.
    std::exception_ptr failure;
    const auto guarded = [&] {
        try {
            work();
        } catch (...) {
            const std::lock_guard lock(done_mutex);
            if (!failure) failure = std::current_exception();
            next = mine.size();
        }
    };
    std::vector<std::thread> threads;
    for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(guarded);
    guarded();
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);

    std::vector<JobResult> results;
    const auto gathered = cluster.gather(packed);
    if (!cluster.root()) return results;
    results.resize(jobs.size());
    for (const auto& part : gathered) unpack(part, campaign, jobs, results);
    return results;
}

}  // namespace aobest::bench
