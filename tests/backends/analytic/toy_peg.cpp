#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

using namespace aobest;
using namespace aobest::test;

TEST_CASE("toy peg: the start distribution is collision-free") {
    const auto toy = analytic::toy_peg();
    const AnalyticDynamics dyn(analytic::PlanarBoxEngine(toy.scene), toy.task.assembly);
    for (std::uint64_t seed = 0; seed < 20; ++seed) CHECK_NOTHROW(dyn.check_start(toy.task.start_belief(10, seed)));
}
