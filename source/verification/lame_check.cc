// A pressurised hole in a body held at the radius b (issue 18's wellbore):
// the radial displacement against Lamé's solution of the thick-walled
// cylinder in plane strain (a disc in 2D, a cylinder along z in 3D) or of
// the thick-walled sphere (a ball in 3D), inner radius a under the
// pressure p, u = 0 at r = b (b = 0: an unbounded body),
//   cylinder: u = A r + B/r,    B = p/(2 mu/a^2 + 2 (lambda + mu)/b^2),
//   sphere:   u = A r + B/r^2,  B = p/(4 mu/a^3 + (3 lambda + 2 mu)/b^3),
// A = -B/b^2 (cylinder), -B/b^3 (sphere). The scene holds its box's sides
// at Lamé's displacement (a layer 2 delta thick removes the surface effect
// there), so the comparison is exact for any b. The rock must carry no
// pore pressure of its own (alpha_r = 0, or an impermeable rock), which
// the scene chooses. Each ring of nodes one dx wide around the hole is
// compared by its mean radial displacement; the first ring is the wall,
// where PD's surface effect sits.
//
// In the fluid-driven kind the hole is a sealed wellbore filled at the
// constant rate Q0 from its centre: p is the injection pressure, and the
// injected volume Q0 t is the hole's growth plus the compression of its
// fluid, Q0 t = p (C + V/K_w), C = dV/dp = 2 pi a u_L(a)/p per unit length
// (4 pi a^2 u_L(a)/p for the sphere), V = pi a^2 (4/3 pi a^3), so the
// injection pressure is compared with Q0 t/(C + V/K_w) as well.
#include <hfpd/elastic_moduli.h>
#include <hfpd/errors.h>
#include <hfpd/number_list.h>
#include <hfpd/verification/exact_solution_check.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace hfpd
{
  namespace
  {
    template <int dim>
    class LameCheck : public ExactSolutionCheck<dim>
    {
    public:
      LameCheck(const Scene<dim> &scene, const Parameters &prm)
        : scene(scene)
        , prm(prm)
      {
        const std::string entry = "entry 'Verification/Exact solution' = lame";
        injected                = prm.scene.kind == "fluid driven";
        if (!injected && prm.scene.kind != "pressure driven")
          throw InputError(entry + " needs 'Scene/Kind' = pressure driven "
                                   "(the hole's pressure is 'Pressure "
                                   "driven/Crack pressure') or fluid driven "
                                   "(fluid injected into the hole).");
        if (scene.holes.size() != 1 || !scene.initial_cracks.empty() ||
            !scene.natural_cracks.empty() ||
            !scene.initial_planar_cracks.empty() ||
            !scene.natural_planar_cracks.empty())
          throw InputError(entry + " needs exactly one hole ('Geometry/Holes') "
                                   "and no cracks.");
        hole = scene.holes.front();
        if (hole.is_cylinder() &&
            std::abs(std::abs(hole.axis[dim - 1]) - 1) > 1e-12)
          throw InputError(entry +
                           ": the cylinder must run along z (axis 0, "
                           "0, 1); it is " +
                           hole.describe() + ".");
        sphere = dim == 3 && !hole.is_cylinder();
        if (injected)
          {
            Q0 = this->require_constant_injection(scene,
                                                  prm,
                                                  entry,
                                                  "the hole's centre");
            if (!hole.contains(scene.sources.front().location))
              throw InputError(entry +
                               ": the injection point must lie in the "
                               "hole (" +
                               hole.describe() + ").");
            // A cylinder through the box: its length along z.
            length = sphere || dim == 2 ?
                       1. :
                       scene.upper_right[dim - 1] - scene.lower_left[dim - 1];
          }
        b = prm.verification.outer_radius;
        if (b > 0 && b <= hole.radius)
          throw InputError("entry 'Verification/Outer radius' = " +
                           number_text(b) + " must exceed the hole's radius (" +
                           number_text(hole.radius) + " m), or be 0.");
        this->require_check_times(prm, entry);
        mu     = shear_modulus(prm.material);
        lambda = lame_lambda(prm.material);
        // The rings reach the nearest side's prescribed layer.
        r_max = 1e300;
        for (unsigned int d = 0; d < (sphere ? dim : 2); ++d)
          r_max = std::min({r_max,
                            hole.centre[d] - scene.lower_left[d],
                            scene.upper_right[d] - hole.centre[d]});
        r_max -= scene.solid_layer_thickness;
        if (!(r_max > hole.radius + scene.dx))
          throw InputError(entry + ": no node lies between the hole and the "
                                   "prescribed layer of the nearest side.");
      }

      void
      setup(const SceneFields<dim> &f) override
      {
        fields    = &f;
        wall_load = f.quasi_static->force_state().hole_wall_load(0);
      }

      std::vector<double>
      stop_times() const override
      {
        return prm.verification.check_times;
      }

      void
      after_step(const TimeGrid &time,
                 const double,
                 const StepResult<dim> &result,
                 CsvFile               &csv) override
      {
        if (!time.is_at_any(prm.verification.check_times))
          return;
        const double t = time.current();
        const double p =
          injected ? this->columns_by_name(result).at("injection_pressure") :
                     scene.crack_pressure->value(Point<1>(t));
        const double a     = hole.radius;
        const double dx    = scene.dx;
        const auto  &solid = *fields->solid;
        const auto  &u     = fields->quasi_static->displacement();
        const auto   n_rings =
          static_cast<unsigned int>(std::ceil((r_max - a) / dx));
        // Per ring: the sums of r, u_r, Lamé's u_r, |u_t| and the count.
        std::vector<double> sums(5 * n_rings, 0.);
        for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
          {
            const auto  &x = solid.position[i];
            const double r = hole.distance(x);
            if (hole.contains(x) || r >= r_max)
              continue;
            // (A wall node on the circle may lie a rounding error inside.)
            const auto k =
              std::min<unsigned int>(n_rings - 1,
                                     std::floor(std::max(0., r - a) / dx));
            const Tensor<1, dim> e = hole.radial(x) / r;
            Tensor<1, dim>       ui;
            for (unsigned int d = 0; d < dim; ++d)
              ui[d] = u[dim * i + d];
            const double u_r = ui * e;
            sums[5 * k] += r;
            sums[5 * k + 1] += u_r;
            sums[5 * k + 2] += radial_displacement(r, p);
            sums[5 * k + 3] += (ui - u_r * e).norm();
            sums[5 * k + 4] += 1;
          }
        Utilities::MPI::sum(sums, solid.communicator(), sums);
        Check check{t, p, 0, 0, 0, 0, 0, 0};
        if (injected)
          {
            check.p_reference = injection_pressure(t);
            csv.row("injection_pressure",
                    this->comparison_row(hole.centre, t, p, check.p_reference));
          }
        for (unsigned int k = 0; k < n_rings; ++k)
          {
            const double n = sums[5 * k + 4];
            if (n == 0)
              continue;
            const double r = sums[5 * k] / n, computed = sums[5 * k + 1] / n,
                         reference = sums[5 * k + 2] / n;
            Point<dim> x           = hole.centre;
            x[0] += r;
            csv.row(k == 0 ? "wall_displacement" : "radial_displacement",
                    this->comparison_row(x, t, computed, reference));
            if (k == 0)
              {
                check.wall_radius    = r;
                check.wall_computed  = computed;
                check.wall_reference = reference;
              }
            else if (r >= a + scene.horizon)
              check.interior_error =
                std::max(check.interior_error,
                         std::abs(computed - reference) / check.wall_reference);
            check.tangential =
              std::max(check.tangential,
                       sums[5 * k + 3] / n / std::abs(computed));
          }
        checks.push_back(check);
      }

      void
      print_summary(ConditionalOStream &out) const override
      {
        std::ostringstream o;
        o << "Verification: Lame's thick-walled "
          << (sphere ? "sphere" : "cylinder (plane strain)")
          << ", a = " << hole.radius << " m, ";
        if (b > 0)
          o << "u = 0 at b = " << b << " m";
        else
          o << "an unbounded body";
        o << ", dx = " << scene.dx << " m, delta = " << scene.horizon
          << " m;\n  the lattice's bonds through the hole put "
          << std::setprecision(4) << wall_load
          << " p times the wall's area on it"
          << (scene.hole_load_correction ? ", corrected to 1" :
                                           " (not corrected)")
          << "\n";
        if (injected)
          o << "  a sealed hole filled at Q0 = " << Q0 << " m^" << dim << "/s"
            << (dim == 3 && !sphere ?
                  " (a cylinder of length " + number_text(length) + " m)" :
                  "")
            << ": p against Q0 t/(C + V/K_w), C = " << std::scientific
            << std::setprecision(4) << compliance()
            << ", V/K_w = " << fluid_volume() / prm.material.fluid_bulk_modulus
            << std::defaultfloat << "\n";
        for (const auto &c : checks)
          {
            const double wall = c.wall_computed / c.wall_reference - 1;
            if (injected)
              o << std::fixed << std::setprecision(3) << "  t = " << c.t
                << " s: p_inj " << 1e-6 * c.p << " MPa, Q0 t/(C + V/K_w) "
                << 1e-6 * c.p_reference << " MPa, " << std::showpos
                << std::setprecision(2) << 100 * (c.p / c.p_reference - 1)
                << std::noshowpos << " %\n";
            o << std::fixed << std::setprecision(3) << "  p = " << 1e-6 * c.p
              << " MPa (t = " << c.t
              << " s): wall (mean r = " << std::setprecision(4) << c.wall_radius
              << " m) u_r " << std::scientific << std::setprecision(4)
              << c.wall_computed << " m, Lame " << c.wall_reference << " m, "
              << std::fixed << std::showpos << std::setprecision(2)
              << 100 * wall << std::noshowpos << " % (target "
              << 100 * prm.verification.tolerance << " %): "
              << (std::abs(wall) <= prm.verification.tolerance ? "met" :
                                                                 "NOT met")
              << "\n    beyond delta from the wall max |u_r - u_L|/u_L(wall) = "
              << std::setprecision(4) << c.interior_error
              << "; largest ring mean |u_t|/|u_r| = " << c.tangential << "\n";
          }
        out << o.str();
      }

      void
      serialize(Checkpoint<dim> &checkpoint) override
      {
        checkpoint.records("check/Lame checks", checks);
      }

    private:
      struct Check
      {
        double t, p, wall_radius, wall_computed, wall_reference, interior_error,
          tangential, p_reference;
      };

      /// dV/dp of the hole (per 'length' of a cylinder).
      double
      compliance() const
      {
        const double a = hole.radius, u_a = radial_displacement(a, 1.);
        return (sphere ? 4 * numbers::PI * a * a :
                         2 * numbers::PI * a * length) *
               u_a;
      }

      /// The hole's volume, all of it fluid.
      double
      fluid_volume() const
      {
        const double a = hole.radius;
        return sphere ? 4. / 3 * numbers::PI * a * a * a :
                        numbers::PI * a * a * length;
      }

      /// The sealed hole's pressure at @p t: Q0 t = p (C + V/K_w).
      double
      injection_pressure(const double t) const
      {
        return Q0 * t /
               (compliance() +
                fluid_volume() / prm.material.fluid_bulk_modulus);
      }

      /// Lamé's radial displacement at @p r under the pressure @p p.
      double
      radial_displacement(const double r, const double p) const
      {
        const double a = hole.radius;
        if (sphere)
          {
            const double B =
              p / (4 * mu / (a * a * a) +
                   (b > 0 ? (3 * lambda + 2 * mu) / (b * b * b) : 0.));
            return (b > 0 ? -B / (b * b * b) * r : 0.) + B / (r * r);
          }
        const double B =
          p / (2 * mu / (a * a) + (b > 0 ? 2 * (lambda + mu) / (b * b) : 0.));
        return (b > 0 ? -B / (b * b) * r : 0.) + B / r;
      }

      const Scene<dim>       &scene;
      const Parameters       &prm;
      const SceneFields<dim> *fields = nullptr;
      Hole<dim>               hole;
      bool                    sphere = false;
      /// Fluid-driven: fluid injected at the rate Q0 into the hole.
      bool               injected = false;
      double             Q0 = 0, length = 1;
      double             b = 0, mu = 0, lambda = 0, r_max = 0, wall_load = 1;
      std::vector<Check> checks;
    };
  } // namespace

  HFPD_REGISTER_EXACT_SOLUTION_CHECK(
    LameCheck,
    7,
    "lame",
    "a pressurised hole (a disc, a cylinder along z or a ball): the radial "
    "displacement of each ring of nodes around it at the 'Check times' "
    "against Lame's thick-walled cylinder (plane strain) or sphere with u "
    "= 0 at 'Outer radius'.")
} // namespace hfpd
