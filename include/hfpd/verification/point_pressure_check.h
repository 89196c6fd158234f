// hfpd: what the consolidation checks that compare the pore pressure at
// fixed points share: the points, which of them count for the verdict, the
// evaluator, and the 'Verification/Check times' the run lands on. A point
// counts when it lies 2 delta from every side: within a horizon of a side
// the PD families are truncated (also at rollers, which are planes of
// symmetry for a continuum but not for the PD families), and the PD
// skeleton there is not in the state of an exact solution.
#ifndef hfpd_point_pressure_check_h
#define hfpd_point_pressure_check_h

#include <hfpd/errors.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/verification/exact_solution_check.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace hfpd
{
  template <int dim>
  class PointPressureCheck : public ExactSolutionCheck<dim>
  {
  public:
    void
    setup(const SceneFields<dim> &f) override
    {
      fields = &f;
      evaluator =
        std::make_unique<PointEvaluator<dim>>(f.flow.dof_handler(), points);
    }

    std::vector<double>
    stop_times() const override
    {
      return prm.verification.check_times;
    }

  protected:
    /// @p name: the check's 'Verification/Exact solution' as the messages
    /// quote it. Both checks
    /// compare a consolidation scene whose storage S enters their exact
    /// solution; throws InputError otherwise.
    PointPressureCheck(const Scene<dim>  &scene,
                       const Parameters  &prm,
                       const std::string &name)
      : prm(prm)
      , scene(scene)
      , entry("entry 'Verification/Exact solution' = " + name)
    {
      if (prm.scene.kind != "consolidation")
        throw InputError(entry + " needs 'Scene/Kind' = consolidation.");
      if (prm.material.storage_model != StorageModel::given)
        throw InputError(entry + " uses the storage coefficient S: set "
                                 "'Material/Storage model' = given.");
    }

    /// Add the point @p x; it counts when it lies 2 delta from every side.
    void
    add_point(const Point<dim> &x)
    {
      bool inside = true;
      for (unsigned int d = 0; d < dim; ++d)
        inside = inside && std::min(x[d] - scene.lower_left[d],
                                    scene.upper_right[d] - x[d]) >=
                             2 * scene.horizon * (1 - 1e-12);
      points.push_back(x);
      compared.push_back(inside);
    }

    /// Throws InputError when no point counts; @p where names the points
    /// ("no point of WHERE lies ...").
    void
    require_compared_point(const std::string &where) const
    {
      if (std::none_of(compared.begin(), compared.end(), [](bool c) {
            return c;
          }))
        throw InputError(entry + ": no point of " + where +
                         " lies 2 delta from every side; enlarge the box.");
    }

    /// Whether the step that ended at @p time is compared.
    bool
    due(const TimeGrid &time) const
    {
      return time.is_at_any(prm.verification.check_times);
    }

    /// The pressure at the points.
    std::vector<double>
    pressure_at_points() const
    {
      return evaluator->evaluate(fields->flow.pressure());
    }

    const Parameters &prm;
    const Scene<dim> &scene;
    /// "entry 'Verification/Exact solution' = NAME", for the messages.
    const std::string       entry;
    const SceneFields<dim> *fields = nullptr;
    std::vector<Point<dim>> points;
    std::vector<bool>       compared; // 2 delta from every side

  private:
    std::unique_ptr<PointEvaluator<dim>> evaluator;
  };
} // namespace hfpd

#endif
