// The factory of an assembly problem (assembly/assembly_problem.hpp): the
// judged and planning models of a task, with the cost a template parameter,
// and the planner over the planning model.
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace aobest;
using namespace aobest::test;

namespace {

// A cost of one's own: a constant rate per alive particle, whatever the
// impedance does, on top of the time floor it is made from. A trajectory of
// T seconds then costs T (l_min + rate) while any particle is alive.
class FlatRate {
public:
    explicit FlatRate(double time_rate_W) : time_rate_W_(time_rate_W) {}
    [[nodiscard]] double particle_rate(const ImpedanceSample&) const noexcept { return 5.0; }
    [[nodiscard]] double time_rate() const noexcept { return time_rate_W_; }

private:
    double time_rate_W_;
};

// One that cannot be made from a number: it must be given as a value.
struct Fixed {
    double rate = 0.5;
    [[nodiscard]] double particle_rate(const ImpedanceSample& s) const noexcept { return s.wrench.norm(); }
    [[nodiscard]] double time_rate() const noexcept { return rate; }
};

AssemblyProblem<analytic::PlanarBoxEngine> toy_problem(const analytic::ToyPeg& toy) {
    return make_problem(analytic::PlanarBoxEngine(toy.scene), analytic::PlanarBoxEngine(toy.scene), toy.task);
}

}  // namespace

TEST_CASE("a cost of one's own, made from the task's time floor, is the cost of every node of the tree") {
    auto toy = analytic::toy_peg();
    toy.task.time_rate_W = 0.25;
    const auto problem =
        make_problem<FlatRate>(analytic::PlanarBoxEngine(toy.scene), analytic::PlanarBoxEngine(toy.scene), toy.task);
    CHECK(problem.judged.cost().time_rate() == 0.25);
    CHECK(problem.planning.cost().time_rate() == 0.25);

    auto planner = problem.make_planner(4, 3);
    Termination stop = Termination::after_iterations(300);
    (void)planner.plan(stop);
    REQUIRE(planner.node_count() > 20);
    std::size_t checked = 0;
    for (std::size_t i = 1; i < planner.node_count(); ++i) {
        const auto& node = planner.tree()[i];
        if (node.belief.alive_count() != node.belief.particle_count()) continue;  // all alive along the path
        // Cost-to-come is the trajectory time times (l_min + 5 W): SpringWork's would be nothing like it.
        CHECK(node.cost == doctest::Approx(node.belief.time_s * (0.25 + 5.0)).epsilon(1e-9));
        ++checked;
    }
    CHECK(checked > 10);

    // The paper's cost on the same tree's first expansions is not that.
    const auto spring = toy_problem(toy);
    auto spring_planner = spring.make_planner(4, 3);
    Termination same = Termination::after_iterations(300);
    (void)spring_planner.plan(same);
    REQUIRE(spring_planner.node_count() > 1);
    const auto& first = spring_planner.tree()[1];
    CHECK(first.cost != doctest::Approx(first.belief.time_s * (0.25 + 5.0)).epsilon(1e-3));
}

TEST_CASE("a cost given as a value must have the task's time floor, else the field is named") {
    auto toy = analytic::toy_peg();
    toy.task.time_rate_W = 0.5;
    const analytic::PlanarBoxEngine engine(toy.scene);
    const auto problem = make_problem(engine, engine, toy.task, Fixed{0.5});
    CHECK(problem.planning.cost().time_rate() == 0.5);
    toy.task.time_rate_W = 0.01;
    CHECK_THROWS_WITH_AS((void)make_problem(engine, engine, toy.task, Fixed{0.5}),
                         doctest::Contains("cost.time_rate: value 0.5 differs from the task's time_rate_W = 0.01"),
                         InvalidInput);
}

TEST_CASE("the planning model carries the task's margins, the judged one the task's limits") {
    auto toy = analytic::toy_peg();
    toy.task.margins.wrench_fraction = 0.5;
    const auto problem = toy_problem(toy);
    CHECK(problem.judged.params().limits.max_force_N == toy.task.assembly.limits.max_force_N);
    CHECK(problem.planning.params().limits.max_force_N == 0.5 * toy.task.assembly.limits.max_force_N);
}

TEST_CASE("a problem whose start overlaps the environment is refused before any planning") {
    auto toy = analytic::toy_peg();
    toy.task.start.position = Vector3(0.02, 0.0, 0.02);  // the peg's bottom 5 mm inside the block's top face
    CHECK_THROWS_WITH_AS((void)toy_problem(toy), doctest::Contains("start.particles[0]"), InvalidInput);
}
