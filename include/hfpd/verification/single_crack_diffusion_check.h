// hfpd: the check 'single crack diffusion' (paper Ex. 2): P/P0 along the
// first initial crack against Eq. 4.3 at the times T_d = D t/L^2 of
// 'Verification/Dimensionless times T_d'.
#ifndef hfpd_single_crack_diffusion_check_h
#define hfpd_single_crack_diffusion_check_h

#include <hfpd/point_evaluator.h>
#include <hfpd/verification/exact_solution_check.h>

#include <memory>

namespace hfpd
{
  template <int dim>
  class SingleCrackDiffusionCheck : public ExactSolutionCheck<dim>
  {
  public:
    /// Throws InputError if the scene has no initial crack.
    SingleCrackDiffusionCheck(const Scene<dim> &scene, const Parameters &prm);

    /// The comparison times from D = k_f/(mu_w s_f) of the given aperture;
    /// InputError if one lies after 'Time/End time'.
    void
    setup(const SceneFields<dim> &fields) override;

    std::vector<double>
    stop_times() const override;

    void
    after_step(const TimeGrid        &time,
               const double           dt,
               const StepResult<dim> &result,
               CsvFile               &csv) override;

    void
    print_summary(ConditionalOStream &out) const override;

    void
    serialize(Checkpoint<dim> &checkpoint) override;

  private:
    struct Comparison
    {
      double T_d, time;
      double max_error = -1; // max |P - P_exact|/P0 over the points
    };
    const Scene<dim>                    &scene;
    const Parameters                    &prm;
    const SceneFields<dim>              *fields = nullptr;
    double                               crack_length;
    std::vector<Comparison>              comparisons;
    std::unique_ptr<PointEvaluator<dim>> evaluator;
  };
} // namespace hfpd

#endif
