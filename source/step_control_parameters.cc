#include <hfpd/selection_parameter.h>
#include <hfpd/step_control_parameters.h>

namespace hfpd
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void
  StepControlParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    add_selection(
      prm,
      "Step control",
      control,
      "'fixed': every step is 'Time step' ('Refined time step' after "
      "'Refine after'), shortened only to land on the sample, check and end "
      "times. 'adaptive': 'Time step' is the first step; each next one "
      "follows the estimated error of the pressure (implicit Euler against "
      "its linear predictor) to 'Step tolerance', and a step is rejected and "
      "repeated shorter when its estimate exceeds twice the tolerance, when "
      "it breaks more than 'Maximum bonds broken per step' bonds, or when a "
      "solver or the coupling does not converge (doc/accuracy_cost.md). The "
      "steps still land on the sample, check and end times.",
      SelectionNames<StepControl>{{StepControl::fixed, "fixed"},
                                  {StepControl::adaptive, "adaptive"}});
    prm.add_parameter("Step tolerance",
                      tolerance,
                      "'Step control = adaptive': the estimated local error "
                      "of one step in the pressure (max over the nodes), "
                      "relative to the largest |p| of the run so far.",
                      Double(1e-12, 1));
    prm.add_parameter("Maximum step growth",
                      max_growth,
                      "'Step control = adaptive': a step is at most this "
                      "many times the last one.",
                      Double(1, 100));
    prm.add_parameter("Rejected step factor",
                      rejection_factor,
                      "'Step control = adaptive': a step rejected for its "
                      "broken bonds or a failed solve is repeated with this "
                      "fraction of its length (one rejected for its error "
                      "with the error's own prediction, if smaller).",
                      Double(0.01, 0.9));
    prm.add_parameter("Minimum time step",
                      min_step,
                      "'Step control = adaptive': no step is cut below this "
                      "[s] (0: 1e-3 'Time step'); a step of this length is "
                      "accepted whatever its error and bonds, and its failed "
                      "solve stops the run.",
                      Double(0));
    prm.add_parameter("Maximum time step",
                      max_step,
                      "'Step control = adaptive': no step grows beyond this "
                      "[s] (0: no limit but the sample, check and end times).",
                      Double(0));
    prm.add_parameter("Maximum bonds broken per step",
                      max_bonds_broken,
                      "'Step control = adaptive': a step that breaks more "
                      "bonds than this is repeated shorter, down to 'Minimum "
                      "time step' (0: no limit). It resolves the time at "
                      "which a crack starts to grow; a burst that no "
                      "shorter step avoids is taken at the minimum step.",
                      Integer(0));
    prm.leave_subsection();
  }
} // namespace hfpd
