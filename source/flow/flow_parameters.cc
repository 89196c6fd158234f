#include <hfpd/flow/flow_parameters.h>
#include <hfpd/selection_parameter.h>

namespace hfpd
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  namespace
  {
    const SelectionNames<LinearSolverType> linear_solver_type_names = {
      {LinearSolverType::cg_amg, "cg amg"},
      {LinearSolverType::cg_amg_low_memory, "cg amg low memory"},
      {LinearSolverType::direct, "direct"}};
  } // namespace

  const std::string &
  name_of(const LinearSolverType type)
  {
    return name_in(linear_solver_type_names, type);
  }

  void
  FlowParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow");
    add_selection(
      prm,
      "Pressure stabilisation",
      pressure_stabilisation,
      "The term beta_s L (p^{n+1} - p^n) of Rodrigo et al. (2016) in the "
      "fluid row, L the Q1 Laplacian, beta_s = alpha^2 h^2/(4 (lambda + "
      "2 mu)) per element, times the rock's share 1 - chi_f (none in the "
      "fracture zone, whose conductance keeps the pressure smooth; with "
      "'Crack volume coupling = cut cells' 0 in a cut cell, 1 elsewhere): it "
      "removes the checkerboard of equal-order Q1 "
      "u-p in the undrained limit (small storage, sudden loads, the dt = 0 "
      "step). 'Rodrigo et al. 2016': wherever the flow is coupled to the "
      "skeleton (the monolithic consolidation, dt = 0 included, and the "
      "fixed-stress iteration and stabilised single pass of fluid-driven "
      "scenes); 'automatic': in the consolidation kind and the monolithic "
      "fluid-driven step (in a tight rock without it, p oscillates by "
      "+-2 MPa around a 0.45 MPa crack and a cascade shatters the box, "
      "doc/verification.md), not in the fixed-stress iteration and the "
      "single passes (on tests/scenes/fluid_driven_small it lowered the "
      "peak injection pressure by 12 % before the fracture zone was left "
      "out); 'none': the paper's scheme. "
      "The term vanishes at a steady state; the fluid it carries through "
      "the pressure sides is the column stabilisation_volume of "
      "statistics.csv.",
      SelectionNames<PressureStabilisation>{
        {PressureStabilisation::automatic, "automatic"},
        {PressureStabilisation::none, "none"},
        {PressureStabilisation::rodrigo_2016, "Rodrigo et al. 2016"}});
    prm.leave_subsection();
  }

  void
  TimeParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    prm.add_parameter("End time", end_time, "End of the run [s].", Double(0));
    prm.add_parameter("Time step",
                      time_step,
                      "Time step dt [s]; steps are shortened to land "
                      "exactly on sample and verification times.",
                      Double(1e-300));
    prm.add_parameter("Refined time step",
                      refined_time_step,
                      "If > 0: the time step after 'Refine after' [s], to "
                      "resolve an event (crack initiation) finely after a "
                      "coarse approach.",
                      Double(0));
    prm.add_parameter("Refine after",
                      refine_after,
                      "Time from which 'Refined time step' is used [s].",
                      Double(0));
    prm.add_parameter("Theta",
                      theta,
                      "Theta of the time scheme (Eq. 3.3.2): 1 implicit "
                      "Euler (safe), 0.5 Crank-Nicolson (oscillates after "
                      "sudden loads).",
                      Double(0.5, 1));
    add_selection(
      prm,
      "Storage matrix",
      storage_matrix,
      "'consistent': S = int N^T s N as in the paper (Eq. 3.1.4); 'lumped': "
      "its row sums on the diagonal, which keeps p between its boundary and "
      "initial values where storage dominates (nearly impermeable rock next "
      "to a crack, small dt), at the price of a little more smearing.",
      SelectionNames<StorageMatrix>{{StorageMatrix::consistent, "consistent"},
                                    {StorageMatrix::lumped, "lumped"}});
    prm.leave_subsection();
  }

  void
  LinearSolverParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    add_selection(prm,
                  "Type",
                  type,
                  "'cg amg': Trilinos CG preconditioned by ML smoothed-"
                  "aggregation multigrid (fastest); 'cg amg low memory': "
                  "unsmoothed aggregation with a W-cycle (about 15 % less "
                  "memory, more CG iterations); 'direct': Trilinos "
                  "Amesos (KLU) sparse direct solver, for small problems.",
                  linear_solver_type_names);
    prm.add_parameter("Relative tolerance",
                      relative_tolerance,
                      "CG stops when |r| <= tolerance |b|.",
                      Double(1e-16, 1));
    prm.add_parameter("Maximum iterations",
                      max_iterations,
                      "CG iterations before the run stops with an error.",
                      Integer(1));
    prm.leave_subsection();
  }
} // namespace hfpd
