#include <hfpd/errors.h>
#include <hfpd/verification/one_dimensional_consolidation.h>

#include <cmath>
#include <iomanip>

namespace hfpd
{
  template <int dim>
  OneDimensionalConsolidation<dim>::OneDimensionalConsolidation(
    const Scene<dim> &scene,
    const Parameters &prm)
    : prm(prm)
  {
    const auto  &m     = prm.material;
    const double E     = m.youngs_modulus;
    const double nu    = m.poissons_ratio;
    const double alpha = m.biot_coefficient;
    const double S     = m.storage_coefficient;
    if (prm.scene.kind != "consolidation")
      throw InputError("entry 'Verification/Exact solution' = '1d "
                       "consolidation' needs 'Scene/Kind' = consolidation.");
    if (m.storage_model != StorageModel::given || !(S > 0))
      throw InputError("entry 'Verification/Exact solution' = '1d "
                       "consolidation' uses the storage S of Eqs. 4.1-4.2: "
                       "set 'Material/Storage model' = given and 'Storage "
                       "coefficient s_r' > 0.");
    // A frictionless rigid plate with a total force loads the column's
    // face as a uniform traction does: the 1-D strain is uniform across.
    const auto &loaded = scene.solid_sides[0];
    if ((loaded.type != SolidBoundaryType::traction &&
         !(loaded.type == SolidBoundaryType::rigid_plate &&
           loaded.plate_load == PlateLoad::force)) ||
        !scene.flow_sides[0].prescribed_pressure)
      throw InputError("entry 'Verification/Exact solution' = '1d "
                       "consolidation': the column is loaded and drained on "
                       "its Left side; set 'Solid boundary conditions/Left/"
                       "Type' = traction (or 'rigid plate' with 'Plate load' "
                       "= force) and 'Flow boundary conditions/Left/Type' = "
                       "pressure.");
    for (const double t : prm.verification.check_times)
      if (t > prm.time.end_time)
        throw InputError("entry 'Verification/Check times': " +
                         std::to_string(t) + " lies after 'Time/End time'.");
    a  = (1 + nu) * (1 - 2 * nu) / (E * (1 - nu));
    b  = a / (1 + a * alpha * alpha / S);
    v  = (a - b) / (a * alpha);
    c  = m.permeability / ((a * alpha * alpha + S) * m.fluid_viscosity);
    x0 = scene.lower_left[0];
    L  = scene.upper_right[0] - x0;
    P0 = prm.verification.reference_pressure;
    Point<dim> axis;
    for (unsigned int d = 1; d < dim; ++d)
      axis[d] = 0.5 * (scene.lower_left[d] + scene.upper_right[d]);
    for (const double s : {0.1, 0.25, 0.5, 0.75, 1.0})
      {
        p_points.push_back(axis);
        p_points.back()[0] = x0 + s * L;
      }
    for (const double s : {0.0, 0.25, 0.5, 0.75})
      {
        u_points.push_back(axis);
        u_points.back()[0] = x0 + s * L;
      }
  }

  // The series converge like exp(-M^2 c t/L^2): stop when a term's decay
  // factor falls below 1e-17. term(m, M) is the m-th term without it.
  template <int dim>
  template <typename Term>
  double
  OneDimensionalConsolidation<dim>::series(const double t,
                                           const Term  &term) const
  {
    double sum = 0;
    for (unsigned int m = 0; m < 100000; ++m)
      {
        const double M     = (2 * m + 1) * numbers::PI / 2;
        const double decay = std::exp(-M * M * c * t / (L * L));
        if (decay < 1e-17)
          break;
        sum += term(m, M) * decay;
      }
    return sum;
  }

  template <int dim>
  double
  OneDimensionalConsolidation<dim>::pressure_ratio(const double x,
                                                   const double t) const
  {
    if (t <= 0)
      return x > 0 ? v : 0.;
    return 4 * v / numbers::PI *
           series(t, [&](const unsigned int m, const double M) {
             return std::sin(M * x / L) / (2 * m + 1);
           });
  }

  template <int dim>
  double
  OneDimensionalConsolidation<dim>::settlement_ratio(const double x,
                                                     const double t) const
  {
    const double s = 1 - x / L;
    if (t <= 0)
      return b / a * s;
    const double sum = series(t, [&](const unsigned int m, const double M) {
      return std::cos(M * x / L) / ((2 * m + 1) * (2 * m + 1));
    });
    const double c_m = (a - b) / v;
    return c_m * v / a * (s - 8 / (numbers::PI * numbers::PI) * sum) +
           b / a * s;
  }

  template <int dim>
  void
  OneDimensionalConsolidation<dim>::record(const double               time,
                                           const std::vector<double> &p,
                                           const std::vector<double> &u_x,
                                           CsvFile                   &csv)
  {
    Check check{time, 0, 0, 0};
    for (unsigned int k = 0; k < p_points.size(); ++k)
      {
        const double computed  = p[k] / P0;
        const double reference = pressure_ratio(p_points[k][0] - x0, time);
        check.max_pressure_error =
          std::max(check.max_pressure_error, std::abs(computed - reference));
        csv.row("p/P0",
                this->comparison_row(p_points[k], time, computed, reference));
      }
    for (unsigned int k = 0; k < u_points.size(); ++k)
      {
        const double computed  = u_x[k] / (a * P0 * L);
        const double reference = settlement_ratio(u_points[k][0] - x0, time);
        csv.row("u/(aP0L)",
                this->comparison_row(u_points[k], time, computed, reference));
        if (k == 0)
          {
            check.settlement           = computed;
            check.settlement_reference = reference;
          }
      }
    checks.push_back(check);
  }

  template <int dim>
  void
  OneDimensionalConsolidation<dim>::print_summary(ConditionalOStream &out) const
  {
    const double tolerance = prm.verification.tolerance;
    out << "Verification: 1D consolidation (paper Ex. 1), theta = "
        << prm.time.theta
        << (prm.step_control.control == StepControl::adaptive ?
              ", adaptive steps from dt = " :
              ", dt = ")
        << prm.time.time_step << " s; v = " << std::setprecision(6) << v
        << ", c = " << c << " m^2/s" << std::endl;
    double worst_p = 0, worst_u = 0;
    for (const auto &check : checks)
      {
        const double u_error =
          std::abs(check.settlement / check.settlement_reference - 1);
        out << "  t = " << std::fixed << std::setprecision(1) << std::setw(6)
            << check.time << " s: max |p/P0 - exact| = " << std::setprecision(4)
            << check.max_pressure_error
            << "; top settlement u/(aP0L) = " << check.settlement << " (exact "
            << check.settlement_reference << ", rel. error " << u_error << ")"
            << std::endl;
        if (check.time > 0)
          {
            worst_p = std::max(worst_p, check.max_pressure_error);
            worst_u = std::max(worst_u, u_error);
          }
      }
    out << "  worst for t > 0: |p/P0 - exact| = " << std::setprecision(4)
        << worst_p << " (target <= " << tolerance
        << "): " << (worst_p <= tolerance ? "met" : "NOT met")
        << "; settlement " << worst_u << " (target <= " << tolerance
        << "): " << (worst_u <= tolerance ? "met" : "NOT met") << std::endl;
    out.get_stream().unsetf(std::ios_base::floatfield);
  }

  template <int dim>
  void
  OneDimensionalConsolidation<dim>::setup(const SceneFields<dim> &f)
  {
    fields = &f;
    pressure_evaluator =
      std::make_unique<PointEvaluator<dim>>(f.flow.dof_handler(),
                                            pressure_points());
    displacement_evaluator =
      std::make_unique<PointEvaluator<dim>>(f.flow.dof_handler(),
                                            displacement_points());
  }

  template <int dim>
  std::vector<double>
  OneDimensionalConsolidation<dim>::stop_times() const
  {
    return prm.verification.check_times;
  }

  template <int dim>
  void
  OneDimensionalConsolidation<dim>::after_step(const TimeGrid &time,
                                               const double,
                                               const StepResult<dim> &,
                                               CsvFile &csv)
  {
    if (time.is_at_any(prm.verification.check_times))
      record(time.current(),
             pressure_evaluator->evaluate(fields->flow.pressure()),
             displacement_evaluator->evaluate(
               fields->displacement_component(0)),
             csv);
  }

  template <int dim>
  void
  OneDimensionalConsolidation<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    checkpoint.records("check/consolidation checks", checks);
  }

  template class OneDimensionalConsolidation<2>;
  template class OneDimensionalConsolidation<3>;

  HFPD_REGISTER_EXACT_SOLUTION_CHECK(
    OneDimensionalConsolidation,
    3,
    "1d consolidation",
    "paper Ex. 1, p/P0 and u/(a P0 L) on the central axis of a column loaded "
    "and drained on its Left side against Eqs. 4.1-4.2.")
} // namespace hfpd
