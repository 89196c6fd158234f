// @sect3{Mandel's problem: a free, drained side}
//
// A consolidation scene that models the quarter 0 < x < a, 0 < y < b of
// Mandel's strip (MandelSolution): Left and Bottom are its planes of
// symmetry (rollers, impermeable), Top a frictionless rigid plate carrying
// the force F (per unit thickness, 'Plate load' = force, constant for t >
// 0), impermeable, and Right free and drained (p = 0). The check compares
// p/p_0 along the mid-height line y = b/2 at x/a = 0, 0.2, ..., 0.8 and the
// plate's approach U against b eps_yy(t), at each 'Check times' (t = 0 is
// the undrained step); its verdict takes the points 2 delta from every
// side (PointPressureCheck). This is the scene on which the three
// 'Solid/Pore pressure force' forms are compared next to a free, drained
// side.
#include <hfpd/verification/mandel_solution.h>
#include <hfpd/verification/point_pressure_check.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>

namespace hfpd
{
  namespace
  {
    template <int dim>
    class MandelCheck : public PointPressureCheck<dim>
    {
    public:
      MandelCheck(const Scene<dim> &scene, const Parameters &prm)
        : PointPressureCheck<dim>(scene, prm, "mandel")
        , a(scene.upper_right[0] - scene.lower_left[0])
        , b(scene.upper_right[1] - scene.lower_left[1])
      {
        const auto        &m    = prm.material;
        const std::string &name = this->entry;
        if (dim != 2)
          throw InputError(name + " is a plane-strain solution: set "
                                  "'Dimension' = 2.");
        if (!(m.storage_coefficient > 0))
          throw InputError(name + " uses M = 1/S: set 'Material/Storage "
                                  "coefficient s_r' > 0.");
        const auto &top = scene.solid_sides[3];
        if (scene.solid_sides[0].type != SolidBoundaryType::roller ||
            scene.solid_sides[2].type != SolidBoundaryType::roller ||
            scene.solid_sides[1].type != SolidBoundaryType::free ||
            top.type != SolidBoundaryType::rigid_plate ||
            top.plate_load != PlateLoad::force ||
            !scene.flow_sides[1].prescribed_pressure ||
            scene.flow_sides[0].prescribed_pressure ||
            scene.flow_sides[2].prescribed_pressure ||
            scene.flow_sides[3].prescribed_pressure)
          throw InputError(
            name + " models the quarter of Mandel's strip: 'Solid boundary "
                   "conditions' Left and Bottom 'roller', Right 'free', Top "
                   "'rigid plate' with 'Plate load' = force; 'Flow boundary "
                   "conditions' Right 'pressure' (0), the others 'flux' 0.");
        force = top.plate_value->value(Point<1>(prm.time.end_time));
        for (const double t : prm.verification.check_times)
          if (t > 0 && top.plate_value->value(Point<1>(t)) != force)
            throw InputError(name +
                             ": Mandel's solution is for a plate force "
                             "that is constant after t = 0; the Top "
                             "plate's force changes at t = " +
                             std::to_string(t) + " s.");
        exact =
          std::make_unique<MandelSolution>(m.youngs_modulus,
                                           m.poissons_ratio,
                                           m.biot_coefficient,
                                           m.storage_coefficient,
                                           m.permeability / m.fluid_viscosity,
                                           a,
                                           force);
        for (const double s : {0., 0.2, 0.4, 0.6, 0.8})
          {
            Point<dim> x;
            x[0] = scene.lower_left[0] + s * a;
            x[1] = scene.lower_left[1] + 0.5 * b;
            this->add_point(x);
          }
        this->require_compared_point("the line y = b/2");
      }

      void
      after_step(const TimeGrid &time,
                 const double,
                 const StepResult<dim> &,
                 CsvFile &csv) override
      {
        if (!this->due(time))
          return;
        const auto  &points = this->points;
        const auto  &fields = *this->fields;
        const double t      = time.current();
        const double p0     = exact->initial_pressure();
        Check        check{t, {}, {}, 0, 0};
        const auto   p = this->pressure_at_points();
        for (unsigned int k = 0; k < points.size(); ++k)
          {
            const double x = points[k][0] - fields.scene.lower_left[0];
            check.computed.push_back(p[k] / p0);
            check.reference.push_back(exact->pressure(x, t) / p0);
            csv.row("p/p0",
                    {points[k][0],
                     points[k][1],
                     t,
                     check.computed[k],
                     check.reference[k],
                     std::abs(check.computed[k] - check.reference[k])});
          }
        // The approach, relative to the undrained one of the exact solution.
        const double undrained = -exact->vertical_strain(0) * b;
        check.approach = fields.quasi_static->plate_displacement() / undrained;
        check.approach_reference = -exact->vertical_strain(t) * b / undrained;
        csv.row("U/U_0",
                {fields.scene.lower_left[0] + 0.5 * a,
                 fields.scene.upper_right[1],
                 t,
                 check.approach,
                 check.approach_reference,
                 std::abs(check.approach - check.approach_reference)});
        checks.push_back(check);
      }

      void
      print_summary(ConditionalOStream &out) const override
      {
        const auto  &points    = this->points;
        const auto  &compared  = this->compared;
        const double tolerance = this->prm.verification.tolerance;
        out << std::setprecision(6)
            << "Verification: Mandel's problem, p_0 = F B (1 + nu_u)/(3a) = "
            << exact->initial_pressure()
            << " Pa, B = " << exact->skempton_coefficient()
            << ", nu_u = " << exact->undrained_poissons_ratio()
            << ", c = " << exact->consolidation_coefficient()
            << " m^2/s; p/p_0 (exact) at x/a = 0, 0.2, 0.4, 0.6, 0.8 on y = "
               "b/2 (compared: x/a =";
        for (unsigned int k = 0; k < points.size(); ++k)
          if (compared[k])
            out << " " << std::fixed << std::setprecision(1) << 0.2 * k;
        out << ", 2 delta from every side), and the plate's approach U/U_0"
            << std::endl;
        double worst_p = 0, worst_u = 0;
        for (const auto &check : checks)
          {
            out << "  t = " << std::fixed << std::setprecision(3)
                << std::setw(7) << check.time << " s:" << std::setprecision(4);
            double error = 0;
            for (unsigned int k = 0; k < points.size(); ++k)
              {
                out << " " << check.computed[k] << " (" << check.reference[k]
                    << ")";
                if (compared[k])
                  error =
                    std::max(error,
                             std::abs(check.computed[k] - check.reference[k]));
              }
            const double u_error =
              std::abs(check.approach / check.approach_reference - 1);
            out << "; U/U_0 " << check.approach << " ("
                << check.approach_reference << ")" << std::endl;
            worst_p = std::max(worst_p, error);
            worst_u = std::max(worst_u, u_error);
          }
        out << "  worst: |p/p_0 - exact| = " << worst_p
            << " (target <= " << tolerance
            << "): " << (worst_p <= tolerance ? "met" : "NOT met")
            << "; U/U_0 rel. error " << worst_u << " (target <= " << tolerance
            << "): " << (worst_u <= tolerance ? "met" : "NOT met") << std::endl;
        out.get_stream().unsetf(std::ios_base::floatfield);
      }

      /// Each check as its time, approaches, point count and values.
      void
      serialize(Checkpoint<dim> &checkpoint) override
      {
        std::vector<double> flat;
        for (const auto &c : checks)
          {
            flat.insert(flat.end(),
                        {c.time,
                         c.approach,
                         c.approach_reference,
                         double(c.computed.size())});
            flat.insert(flat.end(), c.computed.begin(), c.computed.end());
            flat.insert(flat.end(), c.reference.begin(), c.reference.end());
          }
        checkpoint.values("check/Mandel checks", flat);
        if (checkpoint.saving())
          return;
        checks.clear();
        for (std::size_t k = 0; k < flat.size();)
          {
            Check      c{flat[k], {}, {}, flat[k + 1], flat[k + 2]};
            const auto n = std::size_t(flat[k + 3]);
            k += 4;
            c.computed.assign(flat.begin() + k, flat.begin() + k + n);
            c.reference.assign(flat.begin() + k + n, flat.begin() + k + 2 * n);
            k += 2 * n;
            checks.push_back(c);
          }
      }

    private:
      struct Check
      {
        double              time;
        std::vector<double> computed, reference;
        double              approach, approach_reference;
      };
      const double                    a, b;
      double                          force = 0;
      std::unique_ptr<MandelSolution> exact;
      std::vector<Check>              checks;
    };
  } // namespace

  HFPD_REGISTER_EXACT_SOLUTION_CHECK(
    MandelCheck,
    5,
    "mandel",
    "Mandel's problem on its quarter (Left, Bottom rollers; Top a rigid "
    "plate under a constant force; Right free and drained): p/p_0 on y = "
    "b/2 and the plate's approach against the exact series.")
} // namespace hfpd
