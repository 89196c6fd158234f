// step-5: your own permeability law and scene kind, registered by name.
//
// @sect3{Introduction}
//
// The steps before this one used hfpd's classes as they are. This one
// extends hfpd without touching the library: a program that links
// hfpd_lib defines
//
// - a permeability law, the relation between a crack's aperture and the
//   permeability of the element it crosses (theory.md section 4), and
// - a scene kind, the physics of one time step and what it records,
//
// registers both by name, and then runs a .prm file that chooses them, with
// the same driver, output and exact-solution check as `hfpd` itself. The
// library works the same way inside: every law under source/coupling/laws/,
// every kind under source/scene_kinds/ and every check under
// source/verification/ registers itself, and nothing else names it
// (doc/architecture.md section 4). So "add a scene kind" is one new file
// and a .prm, here or in the library.
//
// The scene is the paper's Ex. 2 at a small size: a crack through a nearly
// impermeable rock, pressure P0 suddenly at its left end. The new kind
// follows the diffusion front, the point where p = P0/2 (the level is an
// entry of the kind's own subsection 'Diffusion front'), and compares it
// with the front of the exact solution (Eq. 4.3), which moves like
// sqrt(D t).

#include <deal.II/base/mpi.h>

#include <hfpd/coupling/permeability_law.h>
#include <hfpd/errors.h>
#include <hfpd/hydraulic_fracture_problem.h>
#include <hfpd/parameters.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene_kinds/scene_kind.h>
#include <hfpd/verification/single_crack_diffusion.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace hfpd
{
  // @sect3{A permeability law with a residual aperture}
  //
  // A crack that closes does not seal: its rough faces leave a residual
  // hydraulic aperture a_0. The law is the cubic law k_f = a_h^2/12 of
  // Eq. 2.2.8 with a_h = max(a, a_0). A law is two functions: the
  // permeability, and the share of the element that is crack fluid (which
  // sets the fracture storage; the element is the crack, as for the cubic
  // law). In this scene a = 3e-5 m > a_0, so the law must give the cubic
  // law's answer, which the exact-solution check confirms below.
  class ResidualApertureLaw : public PermeabilityLaw
  {
  public:
    static constexpr double residual_aperture = 1e-6; // a_0 [m]

    double
    permeability(const double aperture, const double) const override
    {
      const double a_h = std::max(aperture, residual_aperture);
      return a_h * a_h / 12.;
    }

    double
    fluid_fraction(const double, const double) const override
    {
      return 1.;
    }
  };

  // Registered under the name the .prm file uses in 'Fracture flow/
  // Permeability law'. The position (2) comes after the library's two laws.
  HFPD_REGISTER_PERMEABILITY_LAW(ResidualApertureLaw,
                                 2,
                                 "cubic law with residual aperture",
                                 "k_f = max(a, 1e-6 m)^2/12.")

  // @sect3{A scene kind that follows the diffusion front}
  //
  // A kind says what it needs (no solid here: the skeleton does not move),
  // sets up its own tools once the driver's fields exist, advances one step
  // and names the columns it adds to statistics.csv. Everything else, the
  // time grid, the fluid balance, the probes, VTU files, the exact-solution
  // check and the error handling, is the driver's and the same for every
  // kind.
  // @sect4{The kind's own parameters}
  //
  // A kind may bring a .prm subsection of its own. Its registration names a
  // function that declares it; hfpd calls that function after declaring its
  // own subsections, so the entries are checked like every other (an
  // unknown name or a value out of range stops the run before anything is
  // written). add_parameter() binds each entry to a variable that outlives
  // the run, here one of this file, which the kind reads once the file has
  // been parsed.
  double front_level = 0.5; // p/P0 that marks the front

  void
  declare_diffusion_front_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Diffusion front");
    prm.add_parameter("Front level",
                      front_level,
                      "The pressure p/P0 that marks the diffusion front.",
                      Patterns::Double(0.01, 0.99));
    prm.leave_subsection();
  }

  template <int dim>
  class DiffusionFront : public SceneKind<dim>
  {
  public:
    DiffusionFront(const Parameters &prm)
      : prm(prm)
    {}

    // The front is looked for along the first initial crack; a scene
    // without one is refused before anything is written.
    void
    check_scene(const Scene<dim> &scene) const override
    {
      if (scene.initial_cracks.empty())
        throw InputError("Scene/Kind = diffusion front: the front runs "
                         "along the first initial crack, but 'Cracks/"
                         "Initial cracks' is empty.");
    }

    bool
    needs_solid() const override
    {
      return false;
    }

    // 201 points along the crack, located once. D = k_f/(mu_w s_f) from
    // the coupling's own law and storage, as the check computes it.
    void
    setup(SceneFields<dim> &f) override
    {
      fields               = &f;
      const LineSegment &c = f.scene.initial_cracks.front();
      length               = c.length();
      std::vector<Point<dim>> points;
      for (unsigned int k = 0; k <= 200; ++k)
        {
          Point<dim> p;
          p[0] = c.a[0] + k / 200. * (c.b[0] - c.a[0]);
          p[1] = c.a[1] + k / 200. * (c.b[1] - c.a[1]);
          points.push_back(p);
        }
      along_crack =
        std::make_unique<PointEvaluator<dim>>(f.flow.dof_handler(), points);
      const double a = f.coupling.given_aperture();
      diffusivity    = f.coupling.fracture_permeability(a, f.scene.dx) /
                    (prm.material.fluid_viscosity *
                     f.coupling.fracture_storage(a, f.scene.dx));
    }

    std::vector<std::string>
    statistics_columns() const override
    {
      return {"front_x_over_L", "exact_front_x_over_L"};
    }

    // One step is the flow's theta step (Eq. 3.3.2) in the fixed, cracked
    // skeleton, exactly as in the 'flow only' kind.
    StepResult<dim>
    advance(const double time,
            const double dt,
            const unsigned int,
            const bool properties_changed) override
    {
      StepResult<dim> result;
      result.flow =
        fields->flow.advance(time, dt, fields->coupling, properties_changed);
      return result;
    }

    bool
    updates_properties() const override
    {
      return false;
    }

    // The front: where p/P0 first falls below the front level along the
    // crack, between two points by linear interpolation; 1 once the whole
    // crack is above. The exact front solves P(x, T_d)/P0 = level by
    // bisection (P falls with x).
    std::vector<std::pair<std::string, double>>
    step_columns(const double time) override
    {
      const auto   p  = along_crack->evaluate(fields->flow.pressure());
      const double P0 = prm.verification.reference_pressure;
      front           = 1;
      for (unsigned int k = 1; k < p.size(); ++k)
        if (p[k] / P0 < front_level)
          {
            const double r =
              (p[k - 1] / P0 - front_level) / ((p[k - 1] - p[k]) / P0);
            front = (k - 1 + r) / (p.size() - 1.);
            break;
          }
      const double T_d = diffusivity * time / (length * length);
      double       lo = 0, hi = 1;
      if (SingleCrackDiffusion::pressure_ratio(1, T_d) >= front_level)
        lo = hi = 1;
      for (int i = 0; i < 60 && hi > lo; ++i)
        {
          const double mid = 0.5 * (lo + hi);
          (SingleCrackDiffusion::pressure_ratio(mid, T_d) > front_level ? lo :
                                                                          hi) =
            mid;
        }
      exact_front = 0.5 * (lo + hi);
      worst_error = std::max(worst_error, std::abs(front - exact_front));
      return {{"front_x_over_L", front}, {"exact_front_x_over_L", exact_front}};
    }

    void
    print_progress(ConditionalOStream &out,
                   const unsigned int  step,
                   const double        time,
                   const StepResult<dim> &) const override
    {
      out << "step " << std::setw(5) << step << "  t = " << std::scientific
          << std::setprecision(4) << time << " s  front x/L = " << std::fixed
          << std::setprecision(3) << front << " (exact " << exact_front << ")"
          << std::endl;
    }

    void
    print_summary(ConditionalOStream &out) const override
    {
      out << "Diffusion front (p/P0 = " << std::fixed << std::setprecision(2)
          << front_level << "): x/L = " << std::setprecision(3) << front
          << " at the end, exact " << exact_front
          << "; worst |x - x_exact|/L over the steps = " << std::setprecision(4)
          << worst_error << std::endl;
      out.get_stream().unsetf(std::ios_base::floatfield);
    }

  private:
    const Parameters                    &prm;
    SceneFields<dim>                    *fields = nullptr;
    std::unique_ptr<PointEvaluator<dim>> along_crack;
    double                               length = 0, diffusivity = 0;
    double front = 0, exact_front = 0, worst_error = 0;
  };

  // Registered for 2D and 3D under the name of 'Scene/Kind'; position 4
  // comes after the library's four kinds. The last argument is the
  // function that declares the kind's own subsection.
  HFPD_REGISTER_SCENE_KIND(
    DiffusionFront,
    4,
    "diffusion front",
    "flow only, following the front p/P0 = level along the first initial "
    "crack.",
    declare_diffusion_front_parameters)
} // namespace hfpd

// @sect3{The main function}
//
// The same as hfpd's own main: read the file (the new names are in the
// selections now, since the registrations above ran before main), build
// the driver and run. Bad input stops with exit code 2, numerical trouble
// with 3.
int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  try
    {
      dealii::ParameterHandler handler;
      hfpd::Parameters         prm;
      prm.read(handler, argc > 1 ? argv[1] : "step-5.prm");
      return prm.dimension == 2 ? hfpd::run_scene<2>(prm, handler, comm) :
                                  hfpd::run_scene<3>(prm, handler, comm);
    }
  catch (const hfpd::InputError &e)
    {
      if (root)
        std::cerr << "step-5: input error: " << e.what() << std::endl;
      return 2;
    }
  catch (const hfpd::NumericalError &e)
    {
      if (root)
        std::cerr << "step-5: numerical error: " << e.what() << std::endl;
      return 3;
    }
  return 0;
}

// @sect3{Results}
//
// With step-5.prm (a 0.2 m crack, dx = 10 mm, theta = 1/2, 120 steps to
// T_d = 0.3, about 1 s on one core) the run prints:
//
// clang-format off
//     Verification: single crack diffusion (paper Ex. 2), P/P0 at 20 points along the crack, dx = 0.01 m, theta = 0.5
//       T_d = 0.100: max |P - P_exact|/P0 = 0.0105
//       T_d = 0.200: max |P - P_exact|/P0 = 0.0080
//       T_d = 0.300: max |P - P_exact|/P0 = 0.0062
//       worst = 0.0105 (target <= 0.0600): met
//     Diffusion front (p/P0 = 0.50): x/L = 0.621 at the end, exact 0.615; worst |x - x_exact|/L over the steps = 0.0147
// clang-format on
//
// The exact-solution check is the library's, computed with the new law:
// its errors are those of the cubic law on this grid, since a > a_0. The
// front of the new kind (statistics.csv, columns front_x_over_L and
// exact_front_x_over_L) runs ahead of the exact one by about 0.006 L and
// advances like sqrt(D t): from x/L = 0.214 at t = 1.15e-5 s to 0.443 at
// 4.79e-5 s, a ratio of 2.07 against sqrt(4.79/1.15) = 2.04. Its worst
// error, 0.015 L, is at the first steps, where the front is within two
// cells of the mouth and Crank-Nicolson's start after the sudden pressure
// is still ringing (p_min < 0 in statistics.csv for a few steps). To see
// the law matter, set 'Aperture a' below 1e-6 m: the crack then conducts
// as if its aperture were a_0.
