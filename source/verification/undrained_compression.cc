// @sect3{The undrained response to a sudden all-round pressure}
//
// A consolidation scene whose loaded sides carry a traction of normal
// component -P (the others rollers, planes of symmetry) is, at t = 0+, in a
// uniform total stress -P I. No fluid has moved yet: the fluid content
// alpha eps_v + S p is zero, and the effective stress K_dr eps_v balances
// -P + alpha p, so that inside
//
//   p_u = alpha P / (alpha^2 + K_dr S),
//
// K_dr = lambda + mu in plane strain, lambda + 2 mu / 3 in 3D; the drained
// sides hold p = 0 from t = 0+. The check prints p/p_u at the corner where
// the planes of symmetry meet and along the diagonal from it, and the
// extremes of the whole pressure field (a checkerboard shows as a maximum
// far above 1), at each 'Check times'; t = 0 is the undrained step, whose
// verdict takes the points at least 2 delta from every side: within the
// horizon of a side the PD families are truncated (also at the rollers,
// which are planes of symmetry for a continuum but not for the PD
// families), and the PD skeleton there is not in the uniform state above.
// Later the pressure drains from the loaded sides; at the corner it first
// rises above p_u (the Mandel-Cryer effect) and then decays to 0.
#include <hfpd/elastic_moduli.h>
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
    class UndrainedCompression : public PointPressureCheck<dim>
    {
    public:
      UndrainedCompression(const Scene<dim> &scene, const Parameters &prm)
        : PointPressureCheck<dim>(scene, prm, "'undrained compression'")
      {
        const auto &m = prm.material;
        if (std::none_of(prm.verification.check_times.begin(),
                         prm.verification.check_times.end(),
                         [](const double t) { return t == 0; }))
          throw InputError("entry 'Verification/Check times' must contain 0, "
                           "the undrained step, for 'undrained compression'.");
        const double K_dr  = drained_bulk_modulus<dim>(m);
        const double alpha = m.biot_coefficient;
        P                  = prm.verification.reference_pressure;
        p_u = alpha * P / (alpha * alpha + K_dr * m.storage_coefficient);
        for (const double s : {0., 0.25, 0.5, 0.75})
          {
            Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = scene.lower_left[d] +
                     s * (scene.upper_right[d] - scene.lower_left[d]);
            this->add_point(x);
          }
        this->require_compared_point("the diagonal");
      }

      void
      after_step(const TimeGrid &time,
                 const double,
                 const StepResult<dim> &,
                 CsvFile &csv) override
      {
        if (!this->due(time))
          return;
        const auto &points   = this->points;
        const auto &fields   = *this->fields;
        const auto &pressure = fields.flow.pressure();
        Check       check{time.current(), {}, 1e300, -1e300};
        for (const double p : this->pressure_at_points())
          check.ratios.push_back(p / p_u);
        for (unsigned int k = 0; k < points.size(); ++k)
          {
            std::vector<double> row;
            for (unsigned int d = 0; d < dim; ++d)
              row.push_back(points[k][d]);
            const double reference = time.current() == 0 ? 1. : 0.;
            row.insert(row.end(),
                       {time.current(),
                        check.ratios[k],
                        reference,
                        std::abs(check.ratios[k] - reference)});
            csv.row("p/p_u", row);
          }
        // Owned and ghost entries: the ghosts are other ranks' owned
        // values, so the global extremes are the same.
        const auto &local = pressure.trilinos_vector();
        for (int k = 0; k < local.MyLength(); ++k)
          {
            check.min = std::min(check.min, local[0][k] / p_u);
            check.max = std::max(check.max, local[0][k] / p_u);
          }
        check.min = Utilities::MPI::min(check.min, fields.comm);
        check.max = Utilities::MPI::max(check.max, fields.comm);
        checks.push_back(check);
      }

      void
      print_summary(ConditionalOStream &out) const override
      {
        const auto  &points    = this->points;
        const auto  &compared  = this->compared;
        const double tolerance = this->prm.verification.tolerance;
        out << "Verification: undrained compression, p_u/P = alpha/(alpha^2 "
               "+ K_dr S) = "
            << std::fixed << std::setprecision(6) << p_u / P
            << "; p/p_u at s = 0, 0.25, 0.5, 0.75 of the diagonal from the "
               "corner of the symmetry planes (compared: s =";
        for (unsigned int k = 0; k < points.size(); ++k)
          if (compared[k])
            out << " " << std::setprecision(2) << 0.25 * k;
        out << ", 2 delta from every side)" << std::endl;
        double error = 1e300;
        for (const auto &check : checks)
          {
            out << "  t = " << std::setprecision(3) << std::setw(8)
                << check.time << " s:" << std::setprecision(4);
            for (const double r : check.ratios)
              out << " " << std::setw(7) << r;
            out << "; whole field min " << check.min << ", max " << check.max
                << std::endl;
            if (check.time == 0)
              {
                error = 0;
                for (unsigned int k = 0; k < points.size(); ++k)
                  if (compared[k])
                    error = std::max(error, std::abs(check.ratios[k] - 1));
              }
          }
        out << "  undrained step: max |p/p_u - 1| = " << error
            << " (target <= " << tolerance
            << "): " << (error <= tolerance ? "met" : "NOT met") << std::endl;
        out.get_stream().unsetf(std::ios_base::floatfield);
      }

      /// Each check as its time, extremes, point count and ratios.
      void
      serialize(Checkpoint<dim> &checkpoint) override
      {
        std::vector<double> flat;
        for (const auto &c : checks)
          {
            flat.insert(flat.end(),
                        {c.time, c.min, c.max, double(c.ratios.size())});
            flat.insert(flat.end(), c.ratios.begin(), c.ratios.end());
          }
        checkpoint.values("check/undrained checks", flat);
        if (checkpoint.saving())
          return;
        checks.clear();
        for (std::size_t k = 0; k < flat.size();)
          {
            const auto n = std::size_t(flat[k + 3]);
            checks.push_back({flat[k],
                              std::vector<double>(flat.begin() + k + 4,
                                                  flat.begin() + k + 4 + n),
                              flat[k + 1],
                              flat[k + 2]});
            k += 4 + n;
          }
      }

    private:
      struct Check
      {
        double              time;
        std::vector<double> ratios;
        double              min, max;
      };
      double             P = 0, p_u = 0;
      std::vector<Check> checks;
    };
  } // namespace

  HFPD_REGISTER_EXACT_SOLUTION_CHECK(
    UndrainedCompression,
    4,
    "undrained compression",
    "a consolidation scene under a sudden all-round pressure P ('Reference "
    "pressure P0'): p/p_u, p_u = alpha P/(alpha^2 + K_dr S), at t = 0+ and "
    "at the check times, at the corner of the planes of symmetry and along "
    "the diagonal.")
} // namespace hfpd
