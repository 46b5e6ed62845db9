// A downstream program: plans the toy peg with B-EST for a few hundred
// iterations and prints the tree size. Built against an installed aobest
// (find_package) and an in-tree one (add_subdirectory).
#include <aobest/aobest.hpp>

#include <cstdio>

int main() {
    const auto toy = aobest::analytic::toy_peg();
    const auto dynamics = aobest::make_dynamics(aobest::analytic::PlanarBoxEngine(toy.scene), toy.task);
    auto planner = aobest::make_best(dynamics, toy.task, toy.task.start_belief(4, 1), 1);
    aobest::Termination stop = aobest::Termination::after_iterations(200);
    const auto plan = planner.plan(stop);
    std::printf("consumer: %zu iterations, %zu nodes\n", plan.iterations, planner.node_count());
    return planner.node_count() > 1 ? 0 : 1;
}
