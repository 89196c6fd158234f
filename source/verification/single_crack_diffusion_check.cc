// The pressure diffuses along the first initial crack with
// D = k_f/(mu_w s_f) = K_w k_f/mu_w; T_d = D t/L^2 fixes the times at
// which the profile is compared with Eq. 4.3.
#include <hfpd/errors.h>
#include <hfpd/verification/single_crack_diffusion.h>
#include <hfpd/verification/single_crack_diffusion_check.h>

#include <iomanip>
#include <sstream>

namespace hfpd
{
  template <int dim>
  SingleCrackDiffusionCheck<dim>::SingleCrackDiffusionCheck(
    const Scene<dim> &scene,
    const Parameters &prm)
    : scene(scene)
    , prm(prm)
  {
    if (scene.initial_cracks.empty())
      throw InputError("entry 'Verification/Exact solution' = 'single crack "
                       "diffusion' needs an initial crack ('Cracks/Initial "
                       "cracks' is empty).");
    crack_length = scene.initial_cracks.front().length();
  }

  template <int dim>
  void
  SingleCrackDiffusionCheck<dim>::setup(const SceneFields<dim> &f)
  {
    fields                = &f;
    const auto  &coupling = f.coupling;
    const double aperture = coupling.given_aperture();
    const double D        = coupling.fracture_permeability(aperture, scene.dx) /
                     (prm.material.fluid_viscosity *
                      coupling.fracture_storage(aperture, scene.dx));
    for (const double T_d : prm.verification.dimensionless_times)
      {
        const double t = T_d * crack_length * crack_length / D;
        if (t > prm.time.end_time * (1 + 1e-12))
          {
            std::ostringstream s;
            s << "entry 'Verification/Dimensionless times T_d': T_d = " << T_d
              << " is t = " << t << " s (D = " << D
              << " m^2/s, L = " << crack_length
              << " m), after 'Time/End time' = " << prm.time.end_time << " s.";
            throw InputError(s.str());
          }
        comparisons.push_back({T_d, t});
      }
    const LineSegment      &crack = scene.initial_cracks.front();
    std::vector<Point<dim>> points;
    for (unsigned int k = 1; k <= prm.verification.n_points; ++k)
      {
        const double s = double(k) / prm.verification.n_points;
        Point<dim>   p;
        p[0] = crack.a[0] + s * (crack.b[0] - crack.a[0]);
        p[1] = crack.a[1] + s * (crack.b[1] - crack.a[1]);
        if (dim == 3)
          p[2] = 0.5 * (scene.lower_left[2] + scene.upper_right[2]);
        points.push_back(p);
      }
    evaluator =
      std::make_unique<PointEvaluator<dim>>(f.flow.dof_handler(), points);
  }

  template <int dim>
  std::vector<double>
  SingleCrackDiffusionCheck<dim>::stop_times() const
  {
    std::vector<double> times;
    for (const auto &c : comparisons)
      times.push_back(c.time);
    return times;
  }

  template <int dim>
  void
  SingleCrackDiffusionCheck<dim>::after_step(const TimeGrid &time,
                                             const double,
                                             const StepResult<dim> &,
                                             CsvFile &csv)
  {
    for (auto &c : comparisons)
      if (time.is_at(c.time))
        {
          const auto  &points = evaluator->points();
          const auto   values = evaluator->evaluate(fields->flow.pressure());
          const auto  &crack  = scene.initial_cracks.front();
          const double P0     = prm.verification.reference_pressure;
          c.max_error         = 0;
          for (unsigned int i = 0; i < points.size(); ++i)
            {
              const Point<2> p2(points[i][0], points[i][1]);
              const double   x_over_L = crack.a.distance(p2) / crack_length;
              const double   computed = values[i] / P0;
              const double   reference =
                SingleCrackDiffusion::pressure_ratio(x_over_L, c.T_d);
              const double error = std::abs(computed - reference);
              c.max_error        = std::max(c.max_error, error);
              std::vector<double> row;
              for (unsigned int d = 0; d < dim; ++d)
                row.push_back(points[i][d]);
              row.insert(row.end(),
                         {time.current(), computed, reference, error});
              csv.row("P/P0", row);
            }
        }
  }

  template <int dim>
  void
  SingleCrackDiffusionCheck<dim>::print_summary(ConditionalOStream &out) const
  {
    if (comparisons.empty())
      return;
    out << "Verification: single crack diffusion (paper Ex. 2), P/P0 at "
        << prm.verification.n_points
        << " points along the crack, dx = " << scene.dx
        << " m, theta = " << prm.time.theta << std::endl;
    double worst = 0;
    for (const auto &c : comparisons)
      {
        out << "  T_d = " << std::fixed << std::setprecision(3) << c.T_d
            << ": max |P - P_exact|/P0 = " << std::setprecision(4)
            << c.max_error << std::endl;
        worst = std::max(worst, c.max_error);
      }
    out << "  worst = " << std::fixed << std::setprecision(4) << worst
        << " (target <= " << prm.verification.tolerance
        << "): " << (worst <= prm.verification.tolerance ? "met" : "NOT met")
        << std::endl;
    out.get_stream().unsetf(std::ios_base::floatfield);
  }

  template <int dim>
  void
  SingleCrackDiffusionCheck<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    checkpoint.records("check/diffusion comparisons", comparisons);
  }

  template class SingleCrackDiffusionCheck<2>;
  template class SingleCrackDiffusionCheck<3>;

  HFPD_REGISTER_EXACT_SOLUTION_CHECK(
    SingleCrackDiffusionCheck,
    1,
    "single crack diffusion",
    "paper Ex. 2, P/P0 along the first initial crack against Eq. 4.3.")
} // namespace hfpd
