// hfpd: the entries of 'Time' that choose how long each step is: the fixed
// 'Time step' (the default, which the paper's figures need) or steps that
// follow an estimate of the pressure's error (AdaptiveTimeStep).
#ifndef hfpd_step_control_parameters_h
#define hfpd_step_control_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace hfpd
{
  using dealii::ParameterHandler;

  enum class StepControl
  {
    fixed,
    adaptive
  };

  struct StepControlParameters
  {
    StepControl control = StepControl::fixed;
    /// The estimated local error of a step in p, relative to the largest
    /// |p| of the run so far.
    double tolerance = 1e-3;
    /// The most a step may grow over the last one.
    double max_growth = 2;
    /// What a step rejected for broken bonds or a failed solve is cut to.
    double rejection_factor = 0.5;
    /// 0: 1e-3 'Time step'.
    double min_step = 0;
    /// 0: no limit but the stops (sample, check and end times).
    double max_step = 0;
    /// 0: no limit.
    unsigned int max_bonds_broken = 0;

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
