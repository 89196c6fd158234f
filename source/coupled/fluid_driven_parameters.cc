#include <hfpd/coupled/fluid_driven_parameters.h>
#include <hfpd/selection_parameter.h>

namespace hfpd
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void
  FluidDrivenParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Fluid driven");
    add_selection(
      prm,
      "Coupling scheme",
      coupling_scheme,
      "How the flow and the solid are coupled within a step. 'staggered': "
      "the paper's Sect. 3.4.3, one flow solve with the skeleton's lagged "
      "volume change Q^T (u^n - u^{n-1}), then one solid solve; it is "
      "stable only for a weak coupling, alpha^2/(S K_dr) below about 1 "
      "(doc/theory_fluid_driven.md section 8). 'stabilised staggered': the same single "
      "pass with beta (dp^{n+1} - dp^n), beta = alpha^2/K_dr, added to the "
      "flow row, which damps the lagged coupling for any strength at the "
      "cost of one pass. 'fixed stress': the same two solves "
      "iterated within the step with the fixed-stress storage "
      "alpha^2/K_dr added to the flow matrix, until the pressure stops "
      "changing; it converges to the implicit coupled step for any "
      "coupling strength in a continuous rock, but not where a crack's "
      "opening takes up more volume than the rock's 1/K_dr (a tight rock: "
      "doc/theory_fluid_driven.md section 8). 'monolithic': the u-p system of the step "
      "solved as one (MUMPS LU, factors reused while they contract), bonds "
      "broken on its converged states; converges in any rock, at the cost "
      "of a sparse direct factorisation when dt or, with slow contraction, "
      "the permeability or the bonds change.",
      SelectionNames<CouplingScheme>{
        {CouplingScheme::staggered, "staggered"},
        {CouplingScheme::stabilised_staggered, "stabilised staggered"},
        {CouplingScheme::fixed_stress, "fixed stress"},
        {CouplingScheme::monolithic, "monolithic"}});
    prm.add_parameter("Coupling tolerance",
                      tolerance,
                      "'fixed stress': stop when max |p^{k+1} - p^k| <= "
                      "max(tolerance * max |p^{k+1} - p^n|, "
                      "'Solid/Residual tolerance' * max |p^{k+1}|): the "
                      "second term, the accuracy the solid is solved to, "
                      "takes over near a steady state.",
                      Double(0));
    prm.add_parameter("Maximum coupling iterations",
                      max_iterations,
                      "'fixed stress': iterations per step and round of "
                      "bond breaking before the run stops with an error.",
                      Integer(1));
    prm.add_parameter(
      "Inner solid reduction",
      inner_solid_reduction,
      "'fixed stress': 0 solves the solid to 'Solid/Residual tolerance' in "
      "every coupling iteration. A value r in (0, 0.9] makes each inner "
      "solid solve one Newton step whose CG only cuts the solid residual "
      "by r (newton amg; adr always solves fully), so that the solid "
      "converges together with the pressure. Either way bonds break once "
      "the pressure and the solid have both converged, and the iteration "
      "goes on until a converged state breaks no bond (doc/theory.md "
      "section 8).",
      Double(0, 0.9));
    add_selection(
      prm,
      "Initial guess",
      initial_guess,
      "'fixed stress': where the iteration starts. 'previous step': p^n "
      "and u^n. 'extrapolated': 2 p^n - p^{n-1} and 2 u^n - u^{n-1} (not "
      "on frozen nodes), except on the step after bonds broke, when the "
      "last change holds a jump.",
      SelectionNames<InitialGuess>{
        {InitialGuess::previous_step, "previous step"},
        {InitialGuess::extrapolated, "extrapolated"}});
    add_selection(
      prm,
      "Coupling acceleration",
      acceleration,
      "'fixed stress': how the iterates are relaxed. 'aitken': Aitken's "
      "dynamic relaxation, p^{k+1} = p^k + omega_k (p~ - p^k) with one "
      "scalar omega_k (Irons and Tuck 1969). 'anderson': Anderson "
      "acceleration over the last 'Anderson depth' iterates (Walker and Ni "
      "2011), GMRES on the iteration's residual: where many pressure modes "
      "contract slowly at once (a crack in a tight rock) it needs fewer "
      "iterations. Either changes the iterates, not the converged step.",
      SelectionNames<CouplingAcceleration>{
        {CouplingAcceleration::aitken, "aitken"},
        {CouplingAcceleration::anderson, "anderson"}});
    prm.add_parameter("Anderson depth",
                      anderson_depth,
                      "'Coupling acceleration = anderson': how many past "
                      "iterates' differences enter the next.",
                      Integer(1, 50));
    add_selection(
      prm,
      "Fixed-stress crack compliance",
      crack_compliance,
      "'fixed stress': what the fixed-stress storage of an element adds to "
      "alpha^2/K_dr where the crack runs. 'none': nothing; the iteration "
      "stalls where a crack's opening takes up more volume per unit "
      "pressure than the rock's 1/K_dr (a tight rock). 'elastic estimate': "
      "s C, s the element's crack share (chi_f, or 1 in a cut cell with "
      "'Crack volume coupling = cut cells'), C the crack's opening volume "
      "per unit pressure over the volume of its cells, from the crack's size "
      "at the start of the step (the cluster around the injection point): "
      "dV/dp "
      "= 16 R^3/(3 E') for a penny of radius R in 3D, 2 pi l^2/E' for a "
      "plane crack of half-length l in 2D, E' = E/(1 - nu^2) "
      "(doc/theory_fluid_driven.md section 8). The beta terms cancel at "
      "convergence: the converged step is the same, to the coupling "
      "tolerance.",
      SelectionNames<CrackCompliance>{{CrackCompliance::none, "none"},
                                      {CrackCompliance::elastic_estimate,
                                       "elastic estimate"}});
    prm.leave_subsection();
  }
} // namespace hfpd
