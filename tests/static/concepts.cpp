// Compile-time checks: every shipped type models its concept, and archetypes
// missing one requirement do not. This file compiling is the test: ctest's
// static.concept_checks builds it (tests/CMakeLists.txt).
#include "static/archetypes.hpp"

namespace {

using namespace aobest;
namespace at = aobest::archetype;

using AnalyticDynamics = AssemblyDynamics<analytic::PlanarBoxEngine>;

// Shipped types.
static_assert(Belief<ParticleBelief>);
static_assert(ContactEngine<analytic::PlanarBoxEngine>);
static_assert(DynamicsBackend<AnalyticDynamics>);
static_assert(CostFunction<SpringWork, ImpedanceSample>);
static_assert(GoalRegion<ParticleGoalBall, ParticleBelief>);
static_assert(ControlSampler<PiecewiseLinearVelocity, ParticleBelief, SetPointRamp>);
static_assert(CellMap<GridCellMap6, ParticleBelief::projection_type>);
static_assert(FeasiblePlanner<AssemblyBest<AnalyticDynamics>>);
static_assert(StoppingSampler<PiecewiseLinearVelocity, ParticleBelief, SetPointRamp>);
static_assert(ApproachableGoal<ParticleGoalBall, ParticleBelief>);
static_assert(TargetGoal<ParticleGoalBall, ParticleBelief>);
static_assert(!StoppingSampler<at::Sampler, at::Belief, at::Control>);
static_assert(!HoldingSampler<at::Sampler, at::Belief, at::Control>);
static_assert(!ApproachableGoal<at::Goal, at::Belief>);
static_assert(!TargetGoal<at::Goal, at::Belief>);
// The refinements B-EST uses when they are there: the shipped types model
// them, the minimal archetypes (plain Algorithm 1) do not.
static_assert(AbandoningDynamics<AnalyticDynamics>);
static_assert(GuardedDynamics<AnalyticDynamics>);
static_assert(PoolDynamics<AnalyticDynamics>);
static_assert(SteeringSampler<PiecewiseLinearVelocity, ParticleBelief, SetPointRamp>);
static_assert(ShortcutSampler<PiecewiseLinearVelocity, ParticleBelief, SetPointRamp>);
static_assert(HoldingSampler<PiecewiseLinearVelocity, ParticleBelief, SetPointRamp>);
static_assert(RefiningPlanner<AssemblyBest<AnalyticDynamics>>);
static_assert(SpreadBelief<ParticleBelief>);
static_assert(SpreadCellMap<GridCellMap6, ParticleBelief::projection_type>);
static_assert(!AbandoningDynamics<at::Dynamics>);
static_assert(!GuardedDynamics<at::Dynamics>);
static_assert(!PoolDynamics<at::Dynamics>);
static_assert(!SteeringSampler<at::Sampler, at::Belief, at::Control>);
static_assert(!ShortcutSampler<at::Sampler, at::Belief, at::Control>);
// B-EST refines its solutions only when its sampler can shortcut.
static_assert(!RefiningPlanner<Best<at::Dynamics, at::Goal, at::Sampler, at::Cells>>);
static_assert(!SpreadBelief<at::Belief>);
static_assert(!SpreadCellMap<at::Cells, at::Belief::projection_type>);
static_assert(MaterialEngine<analytic::PlanarBoxEngine>);
static_assert(!MaterialEngine<at::EngineOf<at::World>>);
static_assert(ContactReportingEngine<analytic::PlanarBoxEngine>);
static_assert(ContactReportingEngine<at::EngineOf<at::WorldWithContacts>>);
static_assert(!ContactReportingEngine<at::EngineOf<at::World>>);
static_assert(!ContactReportingEngine<at::EngineOf<at::WorldReturningContacts>>);
static_assert(!ContactReportingEngine<at::EngineOf<at::WorldWithMutatingContacts>>);
// The refinement asks for more than ContactEngine, never less.
static_assert(!ContactReportingEngine<at::EngineOf<at::ContactsWithoutStep>>);

// Archetypes that model the concepts.
static_assert(Belief<at::Belief>);
static_assert(DynamicsBackend<at::Dynamics>);
static_assert(GoalRegion<at::Goal, at::Belief>);
static_assert(ControlSampler<at::Sampler, at::Belief, at::Control>);
static_assert(CellMap<at::Cells, at::Belief::projection_type>);
static_assert(CostFunction<at::Cost, at::Sample>);
static_assert(ContactEngine<at::EngineOf<at::World>>);
static_assert(FeasiblePlanner<Best<at::Dynamics, at::Goal, at::Sampler, at::Cells>>);

// Archetypes missing one requirement.
static_assert(!Belief<at::BeliefWithoutProjection>);
static_assert(!Belief<at::BeliefWithoutDefault>);
static_assert(!DynamicsBackend<at::DynamicsWithoutPropagate>);
static_assert(!DynamicsBackend<at::DynamicsWithWrongPropagate>);
static_assert(!ControlSampler<at::SamplerReturningWrongControl, at::Belief, at::Control>);
static_assert(!CellMap<at::CellsWithoutCostAxis, at::Belief::projection_type>);
static_assert(!CostFunction<at::CostWithoutTimeRate, at::Sample>);
static_assert(!ContactEngine<at::EngineOf<at::WorldWithoutStep>>);
// What the planner and the model move must be movable.
static_assert(!DynamicsBackend<at::DynamicsWithImmovableWorkspace>);
static_assert(!ContactEngine<at::EngineOf<at::ImmovableWorld>>);
static_assert(!ContactEngine<at::ImmovableEngine>);
static_assert(!GoalRegion<at::Sampler, at::Belief>);
// AO-x needs to know when and after how much search each solution came.
static_assert(FeasiblePlanner<at::PlannerOf<at::Plan>>);
static_assert(!FeasiblePlanner<at::PlannerOf<at::PlanWithoutTiming>>);
// A cost of the wrong sample type.
static_assert(!CostFunction<SpringWork, at::Sample>);
// B-EST for an assembly task is built over its planning model only
// (assembly/planning_dynamics.hpp): the judged model is another type.
template <class D>
concept AssemblyPlannable = requires(const D& d, const AssemblyTask& task, ParticleBelief start) {
    make_best(d, task, start, std::uint64_t{1});
};
static_assert(AssemblyPlannable<PlanningDynamics<analytic::PlanarBoxEngine>>);
static_assert(!AssemblyPlannable<AnalyticDynamics>);
// A cost the factories make from the task's time floor takes it as its one argument.
static_assert(CostFromTimeRate<SpringWork>);
static_assert(!CostFromTimeRate<at::Cost>);
// Shipped types are not models of each other's concepts.
static_assert(!DynamicsBackend<analytic::PlanarBoxEngine>);
static_assert(!ContactEngine<AnalyticDynamics>);

}  // namespace

// The planners use no more than their concepts ask: B-EST and AO-x,
// instantiated whole over the archetypes, which have nothing else, compile.
template class aobest::Best<aobest::archetype::Dynamics, aobest::archetype::Goal, aobest::archetype::Sampler,
                            aobest::archetype::Cells>;
template aobest::AnytimeResult<aobest::archetype::Plan> aobest::ao_x(aobest::archetype::PlannerOf<aobest::archetype::Plan>&,
                                                                    aobest::Termination&, const aobest::AoxParams&);
