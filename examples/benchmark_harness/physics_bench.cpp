// aobest-physics-bench: throughput of the physics backends under the
// assembly model, for N = 1 and N = 10 particles:
//  - particle-steps per second in free space and in sliding contact,
//  - B-EST expansions per second on the backend's peg scene,
//  - Bullet on meshes: Peg-3D from its OBJ files (peg-3d-mesh), its block as
//    one triangle mesh, and a round 10 mm peg (a 32-gon) in a round 10.5 mm
//    hole (wedges or one mesh), each with Bullet's primitives fitted and
//    without (every piece a hull), at N = 10 beside the box scene;
//  - the share of planning time spent outside the physics step (planner
//    overhead: impedance, cost, tree, cell map, threads);
//  - B-EST's speed-up on two threads, against a trivially parallel loop in
//    the same run, and the physics time that abandoning lost segments saves;
//  - Bullet's far-pair culling: B-EST on each shipped Bullet scene without
//    and with it, the same tree (checked) in less time.
// Each figure is the median of --repeats runs, on one thread. With --memory,
// only the heap a B-EST tree takes per node (N = 10); with --meshes, only
// Bullet's peg-3d rows and the mesh rows; with --culling, only the culling rows.
//
//   aobest-physics-bench [--seconds 3] [--repeats 3] [--memory | --meshes | --culling]

#include "cli.hpp"
#include "query.hpp"
#include "scenes.hpp"
#include "timed_engine.hpp"

#include <aobest/aobest.hpp>
#ifdef AOBEST_BENCH_WITH_BULLET
#include "peg_geometry.hpp"

#include <aobest/backends/bullet/from_scene_file.hpp>
#endif
#ifdef AOBEST_BENCH_WITH_SIMBODY
#include <aobest/backends/simbody/from_scene_file.hpp>
#endif

#include <chrono>
#include <cstring>
#include <cstdio>
#include <string>
#include <thread>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <malloc.h>  // mallinfo2: heap in use (glibc)

namespace {

using namespace aobest;
using namespace aobest::bench;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Particle-steps per second of `controls` replayed from `start` for `seconds`.
template <class Dynamics>
double particle_steps_per_second(const Dynamics& dyn, const ParticleBelief& start,
                                 const std::vector<SetPointRamp>& controls, double seconds) {
    auto ws = dyn.make_workspace();
    ParticleBelief b = start, next;
    std::size_t steps = 0;
    const auto t0 = Clock::now();
    while (seconds_since(t0) < seconds) {
        b = start;
        for (const auto& u : controls) {
            dyn.propagate(b, u, next, ws);
            std::swap(b, next);
            steps += b.alive_count() * static_cast<std::size_t>(std::lround(u.duration_s / dyn.time_step()));
        }
    }
    return static_cast<double>(steps) / seconds_since(t0);
}

struct Figures {
    double free_steps = 0, contact_steps = 0, expansions = 0, overhead = 0;
};

template <class Engine>
Figures measure(const Engine& engine, AssemblyTask task, std::size_t particles, double seconds, std::size_t repeats) {
    const TimedEngine<Engine> timed(engine);
    task.assembly.threads = 1;
    AssemblyParams unbounded = task.assembly;
    unbounded.bounds = SetPointBounds{};
    const AssemblyDynamics<TimedEngine<Engine>> free_dyn(timed, unbounded);
    const auto dyn = make_planning_dynamics(timed, task);

    // Free space: 20 cm above the scene, sweeping around.
    AssemblyTask lifted = task;
    lifted.start.position.z() += 0.2;
    Twist a = Twist::Zero(), b = Twist::Zero();
    a[0] = 0.04;
    a[2] = 0.02;
    b[0] = -0.04;
    b[4] = 0.2;
    const std::vector<SetPointRamp> sweep{{a, 0.2}, {b, 0.2}, {Twist::Zero(), 0.2}};
    // Contact: beside the hole, 8 mm above the top face (more than 3 σ of
    // the grasp noise, so that no particle starts inside the block), press
    // the set point 8 mm into the face, and slide back and forth along it.
    AssemblyTask touching = task;
    touching.start.position = Vector3(-0.015, 0.0, task.start.position.z() - 0.007);
    Twist press = Twist::Zero(), left = Twist::Zero(), right = Twist::Zero();
    press[2] = -0.04;
    left[0] = -0.01;
    right[0] = 0.01;
    const std::vector<SetPointRamp> slide{{press, 0.4}, {Twist::Zero(), 0.2}, {left, 0.3}, {right, 0.6}, {left, 0.3}};

    std::vector<double> free_runs, contact_runs, expansion_runs, overhead_runs;
    for (std::size_t r = 0; r < repeats; ++r) {
        free_runs.push_back(
            particle_steps_per_second(free_dyn, lifted.start_belief(particles, r, particles == 1), sweep, seconds));
        contact_runs.push_back(
            particle_steps_per_second(free_dyn, touching.start_belief(particles, r, particles == 1), slide, seconds));
        auto planner = make_best(dyn, task, task.start_belief(particles, r, particles == 1), r);
        Termination stop(seconds);
        timed.reset_clock();
        const auto t0 = Clock::now();
        // Replan from scratch until the budget is used: a solved query ends early.
        while (!stop.reached(planner.iterations()))
            if (planner.plan(stop).solved()) planner.restart();
        const double total = seconds_since(t0);
        expansion_runs.push_back(static_cast<double>(planner.iterations()) / total);
        overhead_runs.push_back(1.0 - timed.step_seconds() / total);
    }
    return {median(free_runs), median(contact_runs), median(expansion_runs), median(overhead_runs)};
}

// Seconds B-EST takes for `iterations` expansions (restarting after each
// solution; or AO-B-EST, whose rounds have a cost bound), and the node costs
// of the last tree, to compare trees by.
template <class Dynamics>
std::pair<double, std::vector<double>> timed_best(const Dynamics& dyn, const AssemblyTask& task,
                                                  std::size_t iterations, bool anytime = false) {
    auto planner = make_best(dyn, task, task.start_belief(10, 5), 5);
    Termination stop = Termination::after_iterations(iterations);
    const auto t0 = Clock::now();
    if (anytime) (void)ao_x(planner, stop);
    while (!stop.reached(planner.iterations()))
        if (planner.plan(stop).solved()) planner.restart();
    const double seconds = seconds_since(t0);
    std::vector<double> costs;
    for (const auto& node : planner.tree().nodes()) costs.push_back(node.cost);
    return {seconds, std::move(costs)};
}

bool same_costs(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// What two threads give for work that shares nothing: two one-thread B-EST
// runs at once against one alone.
template <class Engine>
double trivially_parallel_speedup(const Engine& engine, AssemblyTask task, std::size_t iterations) {
    task.planner.threads = 1;
    const auto dyn = make_planning_dynamics(engine, task);
    const double alone = timed_best(dyn, task, iterations).first;
    const auto t0 = Clock::now();
    std::thread other([&] { (void)timed_best(dyn, task, iterations); });
    (void)timed_best(dyn, task, iterations);
    other.join();
    return 2.0 * alone / seconds_since(t0);
}

// B-EST for a fixed number of iterations with 1 and with 2 threads: the
// speed-up, against what a trivially parallel loop gets in the same run, and
// whether both grew the same tree. `batch` 1 splits each expansion's
// particles over the threads; more integrates that many expansions at once.
template <class Engine>
void thread_speedup(const char* backend, const Engine& engine, AssemblyTask task, std::size_t iterations,
                    std::size_t batch) {
    double seconds[2] = {0, 0};
    std::vector<double> costs[2];
    task.planner.batch_size = batch;
    for (const std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
        task.planner.threads = threads;
        const auto dyn = make_planning_dynamics(engine, task);
        std::tie(seconds[threads - 1], costs[threads - 1]) = timed_best(dyn, task, iterations);
    }
    const double trivial = trivially_parallel_speedup(engine, task, iterations);
    const double speedup = seconds[0] / seconds[1];
    const std::string mode = batch > 1 ? "batches of " + std::to_string(batch) : std::string("particle chunks");
    std::printf("%-9s B-EST N = 10, %zu iterations, %s: 1 thread %.2f s, 2 threads %.2f s, speed-up %.2fx "
                "(a trivially parallel loop %.2fx: %.0f %%), same tree: %s (%zu nodes)\n",
                backend, iterations, mode.c_str(), seconds[0], seconds[1], speedup, trivial,
                100.0 * speedup / trivial, same_costs(costs[0], costs[1]) ? "yes" : "NO", costs[0].size());
}

// The physics time that abandoning lost segments saves in AO-B-EST (the tree
// is the same).
template <class Engine>
void abandon_saving(const char* backend, const Engine& engine, AssemblyTask task, std::size_t iterations) {
    const TimedEngine<Engine> timed(engine);
    task.assembly.threads = 1;
    const auto dyn = make_planning_dynamics(timed, task);
    double physics[2] = {0, 0}, total[2] = {0, 0};
    std::vector<double> costs[2];
    for (const bool abandon : {false, true}) {
        task.planner.abandon_lost_segments = abandon;
        timed.reset_clock();
        std::tie(total[abandon], costs[abandon]) = timed_best(dyn, task, iterations, true);
        physics[abandon] = timed.step_seconds();
    }
    std::printf("%-9s AO-B-EST N = 10, %zu iterations, abandoning lost segments: physics %.2f s -> %.2f s "
                "(%.0f %% saved), planning %.2f s -> %.2f s, same tree: %s\n",
                backend, iterations, physics[0], physics[1], 100.0 * (1.0 - physics[1] / physics[0]), total[0],
                total[1], same_costs(costs[0], costs[1]) ? "yes" : "NO");
}

// Heap bytes per tree node of B-EST with N = 10, one tree (no restarts):
// what the heap grew by from `iterations` / 2 to `iterations` expansions
// over the nodes gained (beliefs, cells, the tree's blocks of nodes; not the
// workspace's physics worlds, made once), from
// glibc's allocator statistics (arena and mmapped blocks); and what a node
// and its belief's particles take themselves.
template <class Engine>
void memory_per_node(const char* backend, const Engine& engine, const AssemblyTask& task, std::size_t iterations) {
    const auto heap_in_use = [] {
        const struct mallinfo2 m = mallinfo2();
        return static_cast<double>(m.uordblks + m.hblkhd);
    };
    const auto dyn = make_planning_dynamics(engine, task);
    auto planner = make_best(dyn, task, task.start_belief(10, 5), 5);
    struct Sample {
        double heap, nodes;
    };
    const auto grow_to = [&](std::size_t expansions) {
        Termination stop = Termination::after_iterations(expansions);
        while (!stop.reached(planner.iterations())) (void)planner.plan(stop);
        return Sample{heap_in_use(), static_cast<double>(planner.tree().size())};
    };
    const Sample half = grow_to(iterations / 2);
    const Sample end = grow_to(iterations);
    using Node = typename std::remove_cvref_t<decltype(planner.tree())>::Node;
    std::printf("%-9s B-EST N = 10, nodes %.0f -> %.0f: %.0f bytes of heap per node; a node is %zu bytes, its "
                "particles %zu\n",
                backend, half.nodes, end.nodes, (end.heap - half.heap) / (end.nodes - half.nodes), sizeof(Node),
                10 * sizeof(Particle));
}

#ifdef AOBEST_BENCH_WITH_BULLET
// Peg-3D from its mesh files with other geometry: the block as convex pieces
// (the file's, or the round hole's wedges) or as one triangle mesh, the peg
// the file's or the round 32-gon; the task and the driven inertia stay
// Peg-3D's, so that only the contact geometry differs.
struct MeshRow {
    const char* name;
    bool round, triangles, primitives;
};

bullet::BulletScene mesh_scene(const SceneFile& peg_mesh, const MeshRow& row) {
    bullet::BulletScene scene = bullet::scene_from(peg_mesh);
    HoleBlock block;
    if (row.round) {
        scene.object_pieces = {prism_peg(32, 0.005, 0.025)};
        scene.environment_pieces = hole_block_pieces(block);
    } else {
        block.sides = 4;
        block.hole_radius_m = 0.00525 * std::sqrt(2.0);
    }
    if (row.triangles) {
        scene.environment_pieces.clear();
        scene.environment_meshes = {hole_block_mesh(block)};
    }
    scene.contact.detect_primitives = row.primitives;
    return scene;
}

// The mesh rows at N = 10, and each one's share of the box scene's figures
// in this run.
void mesh_rows(const SceneFile& peg_mesh, const Figures& boxes, double seconds, std::size_t repeats) {
    std::printf("\nbullet on meshes, N = 10, one thread; ratio: this row over peg-3d's boxes in this run\n");
    std::printf("%-44s %14s %14s %12s %14s %12s\n", "scene", "free steps/s", "contact st/s", "expansions/s",
                "contact ratio", "exp. ratio");
    const MeshRow rows[] = {
        {"peg-3d-mesh: OBJ pieces, primitives", false, false, true},
        {"peg-3d-mesh: OBJ pieces as hulls", false, false, false},
        {"square hole as triangle mesh, box peg", false, true, true},
        {"square hole as triangle mesh, hull peg", false, true, false},
        {"round: wedges, cylinder peg", true, false, true},
        {"round: wedges, 32-gon hull peg", true, false, false},
        {"round: triangle mesh, cylinder peg", true, true, true},
        {"round: triangle mesh, 32-gon hull peg", true, true, false},
    };
    for (const MeshRow& row : rows) {
        const Figures f = measure(bullet::BulletEngine(mesh_scene(peg_mesh, row)), peg_mesh.task, 10, seconds, repeats);
        std::printf("%-44s %14.3g %14.3g %12.1f %14.2f %12.2f\n", row.name, f.free_steps, f.contact_steps, f.expansions,
                    f.contact_steps / boxes.contact_steps, f.expansions / boxes.expansions);
    }
}

// B-EST at N = 10 on one thread for a fixed number of expansions on each
// shipped Bullet scene, without and with far-pair culling: the median time
// of each over `repeats`, the speed-up, and whether the trees are the same
// to the bit.
void culling_rows(std::size_t repeats) {
    std::printf("\nbullet far-pair culling (contact.cull_far_pairs), B-EST N = 10, one thread\n");
    std::printf("%-16s %10s %12s %12s %9s %10s\n", "scene", "expansions", "off (s)", "on (s)", "speed-up",
                "same tree");
    const std::pair<const char*, std::size_t> rows[] = {{"peg-3d", 1000},      {"peg-5d", 1000},
                                                        {"puzzle-3d", 1000},   {"puzzle-5d", 1000},
                                                        {"rail-3d", 1000},     {"peg-3d-mesh", 400},
                                                        {"chamfer-peg-3d", 300}, {"round-peg-3d", 100}};
    for (const auto& [name, iterations] : rows) {
        const SceneFile file = load_scene_file(shipped_scene(name));
        AssemblyTask task = file.task;
        task.planner.threads = 1;
        std::vector<double> seconds[2], costs[2];
        for (std::size_t r = 0; r < repeats; ++r)
            for (const bool cull : {false, true}) {
                bullet::BulletScene scene = bullet::scene_from(file);
                scene.contact.cull_far_pairs = cull;
                const auto dyn = make_planning_dynamics(bullet::BulletEngine(scene), task);
                double s = 0.0;
                std::tie(s, costs[cull]) = timed_best(dyn, task, iterations);
                seconds[cull].push_back(s);
            }
        const double off = median(seconds[0]), on = median(seconds[1]);
        std::printf("%-16s %10zu %12.2f %12.2f %8.2fx %10s\n", name, iterations, off, on, off / on,
                    same_costs(costs[0], costs[1]) ? "yes" : "NO");
    }
}
#endif

void print(const char* backend, const char* scene, std::size_t n, const Figures& f) {
    std::printf("%-9s %-8s %3zu %14.3g %14.3g %12.1f %9.1f %%\n", backend, scene, n, f.free_steps, f.contact_steps,
                f.expansions, 100.0 * f.overhead);
}

int run(int argc, char** argv) {
    CommandLine app("aobest-physics-bench",
                    "Physics steps per second of each backend, free and in contact, expansions per second, the "
                    "threads' speed-up and what abandoning a doomed expansion saves; --memory: heap per tree node.");
    double seconds = 3.0;
    std::size_t repeats = 3;
    bool memory = false, meshes = false, culling = false;
    app.add_option("--seconds", seconds, "measuring time of each figure")
        ->type_name("S")
        ->check(positive_number())
        ->capture_default_str();
    app.add_option("--repeats", repeats, "repeats of each figure (the median is printed)")
        ->type_name("R")
        ->check(whole_number(1))
        ->capture_default_str();
    app.add_flag("--memory", memory, "only the heap per tree node");
    app.add_flag("--meshes", meshes, "only Bullet's peg-3d rows and the mesh rows beside them");
    app.add_flag("--culling", culling, "only Bullet's far-pair culling rows");
    if (!app.read(argc, argv)) return 0;
    const analytic::ToyPeg toy = analytic::toy_peg();
    [[maybe_unused]] const SceneFile peg = load_scene_file(shipped_scene("peg-3d"));
    if (memory) {
        memory_per_node("analytic", analytic::PlanarBoxEngine(toy.scene), toy.task, 6000);
#ifdef AOBEST_BENCH_WITH_BULLET
        memory_per_node("bullet", bullet::BulletEngine(bullet::scene_from(peg)), peg.task, 4000);
#endif
        return 0;
    }
#ifdef AOBEST_BENCH_WITH_BULLET
    if (culling) {
        culling_rows(repeats);
        return 0;
    }
#endif
    std::printf("%-9s %-8s %3s %14s %14s %12s %11s\n", "backend", "scene", "N", "free steps/s", "contact st/s",
                "expansions/s", "overhead");
#ifdef AOBEST_BENCH_WITH_BULLET
    if (meshes) {
        const Figures boxes = measure(bullet::BulletEngine(bullet::scene_from(peg)), peg.task, 10, seconds, repeats);
        print("bullet", "peg-3d", 10, boxes);
        mesh_rows(load_scene_file(shipped_scene("peg-3d-mesh")), boxes, seconds, repeats);
        return 0;
    }
#endif
    for (const std::size_t n : {std::size_t{1}, std::size_t{10}})
        print("analytic", "toy-peg", n, measure(analytic::PlanarBoxEngine(toy.scene), toy.task, n, seconds, repeats));
    [[maybe_unused]] Figures bullet_at[2], simbody_at[2];
#ifdef AOBEST_BENCH_WITH_BULLET
    for (const std::size_t n : {std::size_t{1}, std::size_t{10}}) {
        bullet_at[n / 10] = measure(bullet::BulletEngine(bullet::scene_from(peg)), peg.task, n, seconds, repeats);
        print("bullet", "peg-3d", n, bullet_at[n / 10]);
    }
#endif
#ifdef AOBEST_BENCH_WITH_SIMBODY
    for (const std::size_t n : {std::size_t{1}, std::size_t{10}}) {
        simbody_at[n / 10] = measure(simbody::SimbodyEngine(simbody::scene_from(peg)), peg.task, n, seconds, repeats);
        print("simbody", "peg-3d", n, simbody_at[n / 10]);
    }
#endif
    std::printf("steps/s: particle-steps of 1 ms per second, one thread; overhead: planning time outside the "
                "physics step\n");
#ifdef AOBEST_BENCH_WITH_BULLET
    mesh_rows(load_scene_file(shipped_scene("peg-3d-mesh")), bullet_at[1], seconds, repeats);
#endif
#if defined(AOBEST_BENCH_WITH_BULLET) && defined(AOBEST_BENCH_WITH_SIMBODY)
    for (const std::size_t n : {std::size_t{1}, std::size_t{10}})
        std::printf("Bullet / Simbody, N = %zu, this run: %.1fx in contact, %.1fx in free space, %.1fx expansions/s\n",
                    n, bullet_at[n / 10].contact_steps / simbody_at[n / 10].contact_steps,
                    bullet_at[n / 10].free_steps / simbody_at[n / 10].free_steps,
                    bullet_at[n / 10].expansions / simbody_at[n / 10].expansions);
#endif
    std::printf("\n");
    for (const std::size_t batch : {std::size_t{1}, std::size_t{4}}) {
        thread_speedup("analytic", analytic::PlanarBoxEngine(toy.scene), toy.task, 3000, batch);
#ifdef AOBEST_BENCH_WITH_BULLET
        thread_speedup("bullet", bullet::BulletEngine(bullet::scene_from(peg)), peg.task, 1000, batch);
#endif
    }
    abandon_saving("analytic", analytic::PlanarBoxEngine(toy.scene), toy.task, 6000);
#ifdef AOBEST_BENCH_WITH_BULLET
    abandon_saving("bullet", bullet::BulletEngine(bullet::scene_from(peg)), peg.task, 4000);
    culling_rows(repeats);
#endif
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-physics-bench", [&] { return run(argc, argv); });
}
