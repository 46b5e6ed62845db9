// A downstream program: plans the toy peg with B-EST for a few hundred
// iterations, prints the tree size and exports the start of a trajectory
// (which needs aobest::core's nlohmann_json dependency found). Built against
// an installed aobest (find_package) and an in-tree one (add_subdirectory).
#include <aobest/aobest.hpp>
#include <aobest/io/trajectory_export.hpp>

#include <cstdio>
#include <sstream>

int main() {
    const auto toy = aobest::analytic::toy_peg();
    const aobest::analytic::PlanarBoxEngine engine(toy.scene);
    auto planner = aobest::make_problem(engine, engine, toy.task).make_planner(4, 1);
    aobest::Termination stop = aobest::Termination::after_iterations(200);
    const auto plan = planner.plan(stop);
    std::printf("consumer: %zu iterations, %zu nodes\n", plan.iterations, planner.node_count());
    std::ostringstream trajectory;
    aobest::write_trajectory_json(trajectory, {aobest::TrajectorySample{}}, {{"scene", toy.task.name}});
    return planner.node_count() > 1 && !trajectory.str().empty() ? 0 : 1;
}
