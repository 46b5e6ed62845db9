#pragma once
// Umbrella header: the core (concepts, belief, sampling, cost, planners), the
// assembly model and the analytic backend. Needs Eigen only.

#include "aobest/concepts/belief.hpp"
#include "aobest/concepts/cell_map.hpp"
#include "aobest/concepts/contact_engine.hpp"
#include "aobest/concepts/control_sampler.hpp"
#include "aobest/concepts/cost_function.hpp"
#include "aobest/concepts/dynamics_backend.hpp"
#include "aobest/concepts/feasible_planner.hpp"
#include "aobest/concepts/goal_region.hpp"

#include "aobest/belief/adopt_grasps.hpp"
#include "aobest/belief/grasp_noise.hpp"
#include "aobest/belief/particle_belief.hpp"
#include "aobest/cost/spring_work.hpp"
#include "aobest/planners/ao_x.hpp"
#include "aobest/planners/best.hpp"
#include "aobest/planners/best_params.hpp"
#include "aobest/planners/held_out_ao_x.hpp"
#include "aobest/planners/held_out_check.hpp"
#include "aobest/planners/replay.hpp"
#include "aobest/sampling/grid_cell_map.hpp"
#include "aobest/sampling/piecewise_linear_velocity.hpp"

#include "aobest/models/assembly_dynamics.hpp"
#include "aobest/models/assembly_planner.hpp"
#include "aobest/models/assembly_problem.hpp"
#include "aobest/models/assembly_task.hpp"
#include "aobest/models/monte_carlo.hpp"
#include "aobest/models/particle_goal_ball.hpp"
#include "aobest/models/planning_dynamics.hpp"
#include "aobest/models/robust_planning.hpp"

#include "aobest/backends/analytic/planar_box_engine.hpp"
#include "aobest/backends/analytic/toy_peg.hpp"
