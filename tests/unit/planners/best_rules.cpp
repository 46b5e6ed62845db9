// B-EST's isValid rules and its refinements, each seen at work on the toy
// peg (real contact, so particles do break the wrench limit there).

#include "support/analytic_fixtures.hpp"
#include "support/same_plan.hpp"

#include <doctest/doctest.h>

#include <algorithm>

using namespace aobest;
using namespace aobest::test;

namespace {

struct ToyPegPlanner {
    analytic::ToyPeg toy = analytic::toy_peg();
    AnalyticPlanning dynamics = make_planning_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);

    [[nodiscard]] AssemblyBest<AnalyticPlanning> planner(std::uint64_t seed, std::size_t particles = 6) const {
        return make_best(dynamics, toy.task, toy.task.start_belief(particles, seed), seed);
    }

    /// Six grasps of seed 2 above the block's top face, 12 mm beside the hole.
    [[nodiscard]] ParticleBelief beside_the_hole() const {
        ParticleBelief beside = toy.task.start_belief(6, 2);
        for (auto& p : beside.particles) p.pose.position.x() += 0.012;
        beside.set_point.pose.position.x() += 0.012;
        return beside;
    }
};

template <class Planner>
void require_same_tree(const Planner& a, const Planner& b) {
    REQUIRE(a.node_count() == b.node_count());
    for (std::size_t i = 0; i < a.node_count(); ++i) {
        REQUIRE(bitwise_equal(a.tree()[i].belief, b.tree()[i].belief));
        REQUIRE(same_bits(a.tree()[i].cost, b.tree()[i].cost));
    }
}

}  // namespace

TEST_CASE("a child that lost a particle is rejected, and never joins the tree") {
    const ToyPegPlanner toy;
    auto planner = toy.planner(3);
    Termination stop = Termination::after_iterations(1500);
    (void)planner.plan(stop);
    const ExpansionStats& stats = planner.stats();
    CHECK(stats.too_few_survivors > 0);
    CHECK(stats.tried() == planner.iterations());
    CHECK(stats.accepted + 1 == planner.node_count());
    for (const auto& node : planner.tree().nodes()) CHECK(node.belief.alive_count() == 6);
}

TEST_CASE("abandoning lost segments changes the physics spent, not the tree") {
    ToyPegPlanner toy;
    auto abandoning = toy.planner(5);
    toy.toy.task.planner.abandon_lost_segments = false;
    auto complete = toy.planner(5);
    for (const double bound : {std::numeric_limits<double>::infinity(), 0.05}) {
        Termination sa = Termination::after_iterations(abandoning.iterations() + 1200), sb = sa;
        const auto pa = abandoning.plan(sa, bound);
        const auto pb = complete.plan(sb, bound);
        CHECK(pa.solved() == pb.solved());
        if (pa.solved()) CHECK(same_plan(pa, pb));
        require_same_tree(abandoning, complete);
    }
    CHECK(abandoning.stats().abandoned > 0);
    CHECK(complete.stats().abandoned == 0);
    // A child over the cost bound that would also lose a particle may be
    // abandoned for either reason first: only the rejections add up alike.
    auto rejected = [](const ExpansionStats& s) { return s.too_few_survivors + s.over_cost + s.too_long; };
    CHECK(rejected(abandoning.stats()) == rejected(complete.stats()));
    CHECK(abandoning.stats().accepted == complete.stats().accepted);
}

TEST_CASE("the dynamics abandons a segment as soon as too few particles are left") {
    const ToyPegPlanner toy;
    // Straight down at speed onto the block beside the hole: the particles
    // over the top face break the force limit, one by one.
    const ParticleBelief beside = toy.beside_the_hole();
    SetPointRamp dive;
    dive.end_twist[2] = -0.1;
    dive.duration_s = 1.0;  // the set point ends 50 mm lower, 35 mm into the block
    auto ws = toy.dynamics.make_workspace();
    ParticleBelief full, cut;
    const SegmentOutcome complete = toy.dynamics.propagate(beside, dive, full, ws);
    REQUIRE(complete.removed > 0);
    CHECK_FALSE(complete.abandoned);
    const SegmentOutcome early = toy.dynamics.propagate(beside, dive, cut, ws, SegmentLimits{.min_alive = 6});
    CHECK(early.abandoned);
    CHECK(early.removed >= 1);
    CHECK(early.cost < complete.cost);  // it stopped simulating
    // Limits the child meets change nothing, bit for bit.
    ParticleBelief same;
    const SegmentOutcome kept =
        toy.dynamics.propagate(beside, dive, same, ws, SegmentLimits{.min_alive = full.alive_count()});
    CHECK_FALSE(kept.abandoned);
    CHECK(bitwise_equal(same, full));
    CHECK(same_bits(kept.cost, complete.cost));
    // A cost budget below the segment's cost abandons it too.
    const SegmentOutcome costly =
        toy.dynamics.propagate(beside, dive, cut, ws, SegmentLimits{.max_cost = 0.5 * complete.cost});
    CHECK(costly.abandoned);
}

TEST_CASE("the dynamics reports where a move first meets the guard, and cuts the control there") {
    const ToyPegPlanner toy;
    // Down beside the hole onto the block's top face: free flight, then the
    // springs load up as the set point sinks into the block.
    const ParticleBelief beside = toy.beside_the_hole();
    SetPointRamp dive;
    dive.end_twist[2] = -0.05;
    dive.duration_s = 1.0;  // the set point ends 25 mm lower, 10 mm into the block
    auto ws = toy.dynamics.make_workspace();
    ParticleBelief full, guarded;
    const SegmentOutcome plain = toy.dynamics.propagate(beside, dive, full, ws);
    CHECK(plain.guard_step == 0);  // nobody asked
    const double guard = 5.0;
    const SegmentOutcome met = toy.dynamics.propagate(beside, dive, guarded, ws, SegmentLimits{.guard_force = guard});
    CHECK(bitwise_equal(guarded, full));  // the guard changes nothing else
    CHECK(same_bits(met.cost, plain.cost));
    const std::size_t steps = toy.dynamics.steps_of(dive.duration_s);
    REQUIRE(met.guard_step > 0);
    REQUIRE(met.guard_step < steps);

    // The cut control drives those steps and reaches the guard at its end,
    // having been below it one step earlier.
    const SetPointRamp cut = toy.dynamics.truncated(beside, dive, met.guard_step);
    CHECK(toy.dynamics.steps_of(cut.duration_s) == met.guard_step);
    const double share = static_cast<double>(met.guard_step) / static_cast<double>(steps);
    CHECK(cut.end_twist[2] == doctest::Approx(dive.end_twist[2] * share));
    auto mean_force = [&](const ParticleBelief& b) {
        double sum = 0.0;
        for (std::size_t i = 0; i < b.particle_count(); ++i)
            sum += toy.dynamics.impedance().evaluate(b.particles[i], b.grasp_error(i), b.set_point).sample.wrench.head<3>().norm();
        return sum / static_cast<double>(b.particle_count());
    };
    ParticleBelief at_guard, before;
    (void)toy.dynamics.propagate(beside, cut, at_guard, ws);
    (void)toy.dynamics.propagate(beside, toy.dynamics.truncated(beside, dive, met.guard_step - 1), before, ws);
    CHECK(mean_force(at_guard) >= 0.99 * guard);
    CHECK(mean_force(before) < guard * 1.01);
    CHECK(at_guard.set_point.pose.position.z() > full.set_point.pose.position.z());

    // A move that never loads the springs that much reports no guard.
    SetPointRamp rise;
    rise.end_twist[2] = 0.02;
    rise.duration_s = 0.5;
    ParticleBelief up;
    CHECK(toy.dynamics.propagate(beside, rise, up, ws, SegmentLimits{.guard_force = guard}).guard_step == 0);
    CHECK_THROWS_WITH_AS((void)toy.dynamics.truncated(beside, dive, 0), doctest::Contains("truncated.steps"), InvalidInput);
    CHECK_THROWS_WITH_AS((void)toy.dynamics.truncated(beside, dive, steps + 1), doctest::Contains("truncated.steps"),
                         InvalidInput);
}

TEST_CASE("guarded moves add the cut controls as expansions of their own, the same on any number of threads") {
    ToyPegPlanner toy;
    toy.toy.task.planner.guard_force_N = 5.0;
    auto once = toy.planner(7);
    toy.toy.task.planner.threads = 2;  // the particles in two chunks, whose guard steps meet
    auto again = toy.planner(7);
    toy.toy.task.planner.threads = 1;
    toy.toy.task.planner.abandon_lost_segments = false;  // nor on abandoning lost segments
    auto complete = toy.planner(7);
    toy.toy.task.planner.abandon_lost_segments = true;
    Termination sa = Termination::after_iterations(800), sb = sa, sc = sa;
    const auto pa = once.plan(sa);
    const auto pb = again.plan(sb);
    const auto pc = complete.plan(sc);
    CHECK(pa.solved() == pb.solved());
    CHECK(pa.solved() == pc.solved());
    if (pa.solved()) CHECK(same_plan(pa, pb));
    if (pa.solved()) CHECK(same_plan(pa, pc));
    require_same_tree(once, again);
    require_same_tree(once, complete);
    const ExpansionStats& stats = once.stats();
    CHECK(stats.guarded > 0);
    CHECK(stats.tried() == once.iterations());
    // Some node's control is a sibling's cut short: the guarded move of a
    // drawn one that also joined the tree.
    const auto& tree = once.tree();
    std::size_t cuts = 0;
    for (std::size_t i = 1; i < tree.size(); ++i)
        for (std::size_t j = 1; j < tree.size(); ++j) {
            if (j == i || tree[j].parent != tree[i].parent || !(tree[j].control.duration_s > tree[i].control.duration_s))
                continue;
            const std::size_t steps = toy.dynamics.steps_of(tree[i].control.duration_s);
            const SetPointRamp cut = toy.dynamics.truncated(tree[tree[i].parent].belief, tree[j].control, steps);
            if (cut.end_twist == tree[i].control.end_twist) ++cuts;
        }
    CHECK(cuts > 0);
    ToyPegPlanner plain;
    auto off = plain.planner(7);
    Termination sd = Termination::after_iterations(800);
    (void)off.plan(sd);
    CHECK(off.stats().guarded == 0);
    CHECK(algorithm1(toy.toy.task.planner).guard_force_N == 0.0);
}

TEST_CASE("a trajectory longer than T_max is rejected, with or without its physics") {
    for (const bool abandon : {true, false}) {
        CAPTURE(abandon);
        FreeSpaceTask fs;
        fs.task.planner.max_plan_duration_s = 0.6;
        fs.task.planner.abandon_lost_segments = abandon;
        auto planner = fs.planner(2);
        Termination stop = Termination::after_iterations(600);
        CHECK_FALSE(planner.plan(stop).solved());  // the goal is further than 0.6 s
        CHECK(planner.stats().too_long > 0);
        for (std::size_t i = 0; i < planner.tree().size(); ++i) CHECK(planner.time_at(i) <= 0.6);
    }
}

TEST_CASE("the goal bias draws its parents from the closest nodes") {
    // With a bias near 1, almost every parent is one of the few closest
    // nodes: the tree grows down a narrow front toward the goal, and its
    // nodes get closer to the goal than the cells alone bring them.
    auto closest_after = [](double bias) {
        FreeSpaceTask fs;
        fs.task.planner.goal_bias = bias;
        fs.task.planner.guide_nodes = 2;
        auto planner = fs.planner(9);
        Termination stop = Termination::after_iterations(150);
        REQUIRE_FALSE(planner.plan(stop).solved());
        const ParticleGoalBall goal(fs.task.goal);
        double closest = std::numeric_limits<double>::infinity();
        std::size_t depth = 0;
        for (std::size_t i = 0; i < planner.node_count(); ++i) {
            closest = std::min(closest, goal.distance(planner.tree()[i].belief));
            depth = std::max(depth, planner.tree().path_to(i).size());
        }
        return std::pair{closest, depth};
    };
    const auto [unbiased_distance, unbiased_depth] = closest_after(0.0);
    const auto [biased_distance, biased_depth] = closest_after(0.9);
    CHECK(biased_distance < unbiased_distance);
    CHECK(biased_depth > unbiased_depth);
}

TEST_CASE("goal steering expands the goal bias's parents toward the goal's target") {
    // In free space the steered ramps carry the cloud straight to the goal:
    // with every guided parent steered, the goal is reached in fewer
    // expansions than with random controls from the same parents.
    auto expansions_to_goal = [](double share) {
        FreeSpaceTask fs;
        fs.task.planner.goal_bias = 0.5;
        fs.task.planner.goal_steer_share = share;
        fs.task.goal.steer_press_m = 0.0;  // nothing to press into
        auto planner = fs.planner(4);
        Termination stop = Termination::after_iterations(20000);
        REQUIRE(planner.plan(stop).solved());
        return planner.iterations();
    };
    CHECK(expansions_to_goal(1.0) < expansions_to_goal(0.0));
    // The target is the goal pose pressed along the approach from the start.
    FreeSpaceTask fs;
    fs.task.goal.steer_press_m = 0.004;
    const ParticleGoalBall goal(fs.task.planning_goal());
    const Vector3 way = (fs.task.goal.goal.position - fs.task.start.position).normalized();
    CHECK(goal.target().head<3>().isApprox(fs.task.goal.goal.position + 0.004 * way));
    CHECK(algorithm1(fs.task.planner).goal_steer_share == 0.0);
}

TEST_CASE("near the goal B-EST tries the stop controls") {
    FreeSpaceTask fs;
    // A hold longer than any sampled duration (<= 0.3 s) marks the stop controls.
    fs.task.sampler.settle_duration_s = 0.37;
    auto planner = fs.planner(1);
    Termination stop = Termination::after_iterations(20000);
    REQUIRE(planner.plan(stop).solved());
    const ParticleGoalBall goal(fs.task.goal);
    const PiecewiseLinearVelocity sampler(fs.task.sampler, fs.task.dof, fs.dynamics.time_step());
    const auto& nodes = planner.tree().nodes();
    std::size_t holds = 0;
    for (const auto& node : nodes) {
        if (node.parent == nodes.front().parent || !same_bits(node.control.duration_s, 0.37)) continue;
        ++holds;
        // hold <- ramp to rest <- a node near the goal
        const auto& ramp = nodes[node.parent];
        const auto halt = sampler.stop_controls(ramp.belief);
        CHECK(same_controls({ramp.control, node.control}, halt));
        CHECK(goal.near(nodes[ramp.parent].belief));
    }
    CHECK(holds > 0);
}

TEST_CASE("Algorithm 1 as written tries no stop controls and still reaches the goal") {
    FreeSpaceTask fs;
    fs.task.sampler.settle_duration_s = 0.37;  // marks the stop controls, as above
    fs.task.planner = algorithm1(fs.task.planner);
    CHECK(fs.task.planner.goal_bias == 0.0);
    CHECK(fs.task.planner.batch_size == 1);
    CHECK(fs.task.planner.goal_hold_s == 0.0);
    auto planner = fs.planner(1);
    Termination stop = Termination::after_iterations(40000);
    const auto plan = planner.plan(stop);
    REQUIRE(plan.solved());
    CHECK(ParticleGoalBall(fs.task.goal).contains(plan.beliefs.back()));
    for (const auto& node : planner.tree().nodes()) CHECK_FALSE(same_bits(node.control.duration_s, 0.37));
}

TEST_CASE("with a goal hold the plan ends holding its set point still, in the goal before and after") {
    FreeSpaceTask fs;
    fs.task.planner.goal_hold_s = 0.45;  // longer than any sampled or stop control (<= 0.3 s)
    auto planner = fs.planner(1);
    Termination stop = Termination::after_iterations(20000);
    const auto plan = planner.plan(stop);
    REQUIRE(plan.solved());
    REQUIRE(plan.controls.size() >= 2);
    const ParticleGoalBall goal(fs.task.goal);
    const PiecewiseLinearVelocity sampler(fs.task.sampler, fs.task.dof, fs.dynamics.time_step());
    CHECK(same_controls({plan.controls.back()}, {sampler.hold(0.45)}));
    CHECK(plan.controls.back().end_twist.isZero());
    CHECK(goal.contains(plan.beliefs.back()));
    CHECK(goal.contains(plan.beliefs[plan.beliefs.size() - 2]));
    // In free space the parts at rest stay at rest: the first goal node keeps
    // them through its hold, so the plan is the paper's plus the hold.
    auto without = fs;
    without.task.planner.goal_hold_s = 0.0;
    auto paper = without.planner(1);
    Termination stop_paper = Termination::after_iterations(20000);
    const auto plain = paper.plan(stop_paper);
    REQUIRE(plain.solved());
    CHECK(same_controls(plain.controls, {plan.controls.begin(), plan.controls.end() - 1}));
    CHECK(plan.iterations == plain.iterations + 1);
    CHECK(plan.duration_s() == doctest::Approx(plain.duration_s() + 0.45));
}

TEST_CASE("a goal node is a solution only with its hold, which isValid checks like any expansion") {
    FreeSpaceTask fs;
    fs.task.goal.goal = fs.task.start;  // the root is in the goal, at rest
    fs.task.planner.goal_hold_s = 0.3;
    auto held = fs.planner(2);
    Termination stop = Termination::after_iterations(300);
    const auto plan = held.plan(stop);
    REQUIRE(plan.solved());
    REQUIRE(plan.controls.size() == 1);
    CHECK(same_bits(plan.durations_s.front(), 0.3));
    // Under a cost bound below the hold's own cost (its time floor), isValid
    // rejects the hold, so the root is no solution, nor is anything cheaper.
    const double bound = 0.5 * plan.cost;
    auto bounded = fs.planner(2);
    Termination stop_bounded = Termination::after_iterations(300);
    CHECK_FALSE(bounded.plan(stop_bounded, bound).solved());
    CHECK(bounded.stats().over_cost > 0);
    // Without the hold the root itself is the solution.
    fs.task.planner.goal_hold_s = 0.0;
    auto paper = fs.planner(2);
    Termination stop_paper = Termination::after_iterations(300);
    const auto at_root = paper.plan(stop_paper, bound);
    REQUIRE(at_root.solved());
    CHECK(at_root.controls.empty());
}

namespace {
// PiecewiseLinearVelocity without its refinements: a sampler that cannot hold.
struct SampleOnly {
    PiecewiseLinearVelocity inner;
    [[nodiscard]] SetPointRamp sample(const ParticleBelief& belief, Rng& rng) const { return inner.sample(belief, rng); }
};
}  // namespace

TEST_CASE("a goal hold is refused by name when the sampler cannot hold") {
    FreeSpaceTask fs;
    fs.task.planner.goal_hold_s = 0.3;
    const SampleOnly sampler{PiecewiseLinearVelocity(fs.task.sampler, fs.task.dof, fs.dynamics.time_step())};
    CHECK_THROWS_WITH_AS((void)make_best(fs.dynamics, ParticleGoalBall(fs.task.goal), sampler,
                                         GridCellMap6(fs.task.cell_size()), fs.task.start_belief(2, 1), fs.task.planner, 1),
                         doctest::Contains("planner.goal_hold_s"), InvalidInput);
    fs.task.planner.goal_hold_s = 0.0;
    CHECK_NOTHROW((void)make_best(fs.dynamics, ParticleGoalBall(fs.task.goal), sampler, GridCellMap6(fs.task.cell_size()),
                                  fs.task.start_belief(2, 1), fs.task.planner, 1));
}

TEST_CASE("directed expansions: one seed one tree, another tree than EST's, and refused without bounds") {
    FreeSpaceTask fs;
    fs.task.planner.directed_share = 0.3;
    auto a = fs.planner(4);
    auto b = fs.planner(4);
    Termination sa = Termination::after_iterations(20000), sb = sa;
    const auto pa = a.plan(sa);
    const auto pb = b.plan(sb);
    REQUIRE(pa.solved());
    CHECK(same_plan(pa, pb));
    require_same_tree(a, b);
    fs.task.planner.directed_share = 0.0;
    auto est = fs.planner(4);
    Termination sc = Termination::after_iterations(20000);
    CHECK_FALSE(same_plan(est.plan(sc), pa));
    fs.task.planner.directed_share = 0.3;
    fs.task.assembly.bounds = SetPointBounds{};
    CHECK_THROWS_WITH_AS((void)fs.planner(4), doctest::Contains("planner.directed_share"), InvalidInput);
}

TEST_CASE("the spread axis changes where the cells send the search, and keeps one seed one tree") {
    const ToyPegPlanner plain;
    ToyPegPlanner spread;
    spread.toy.task.planner.spread_cell = 0.001;
    auto a = spread.planner(6);
    auto b = spread.planner(6);
    auto c = plain.planner(6);
    Termination sa = Termination::after_iterations(800), sb = sa, sc = sa;
    (void)a.plan(sa);
    (void)b.plan(sb);
    (void)c.plan(sc);
    require_same_tree(a, b);
    CHECK(a.cells().cell_count() > c.cells().cell_count());
}
