// A downstream program: plans the toy peg with B-EST for a few hundred
// iterations and prints the tree size. Built against an installed aobest
// (find_package) and an in-tree one (add_subdirectory).
#include <aobest/aobest.hpp>

#include <cstdio>

int main() {
    const auto toy = aobest::analytic::toy_peg();
    const aobest::analytic::PlanarBoxEngine engine(toy.scene);
    auto planner = aobest::make_problem(engine, engine, toy.task).make_planner(4, 1);
    aobest::Termination stop = aobest::Termination::after_iterations(200);
    const auto plan = planner.plan(stop);
    std::printf("consumer: %zu iterations, %zu nodes\n", plan.iterations, planner.node_count());
    return planner.node_count() > 1 ? 0 : 1;
}
