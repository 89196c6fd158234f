// Sign convention of the u-p coupling (erratum E10), through the monolithic
// consolidation step: an expanding skeleton lowers the pore pressure, a
// compressed one raises it, and injection raises it. A sealed square whose
// boundary layer (2 delta thick) is moved as u = eps (x, y): in the
// undrained step (dt = 0) the fluid balance S p + alpha div u = 0 gives
// p = -2 alpha eps/S everywhere, with either pore-pressure force (the
// interior sees a uniform p, which neither pushes). Printed: p at the
// centre over that value, and the sign.
#include <hfpd/coupled/monolithic_coupled_step.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/point_evaluator.h>

#include "../flow_setup.h"
#include "../tests.h"

using namespace dealii;

double
centre_pressure(const std::string &text, const double dt)
{
  const hfpd::Parameters   &prm = parameters_from(text);
  FlowSetup                 f(prm);
  hfpd::DarcyFlow<2>       &flow = f.flow;
  hfpd::PeridynamicSolid<2> solid(f.scene, flow.dof_handler(), MPI_COMM_WORLD);
  solid.setup(true);
  hfpd::QuasiStaticSolver<2>     quasi_static(solid, prm);
  hfpd::MonolithicCoupledStep<2> step(flow, quasi_static, prm);
  step.advance(0., dt, f.coupling, true, 1);
  hfpd::PointEvaluator<2> centre(flow.dof_handler(), {Point<2>(0.2, 0.2)});
  return centre.evaluate(flow.pressure())[0];
}

std::string
square(const std::string &solid_sides,
       const std::string &pore_force,
       const std::string &extra)
{
  std::string sides;
  for (const char *side : {"Left", "Right", "Bottom", "Top"})
    sides +=
      std::string(" subsection ") + side + "\n" + solid_sides + "\n end\n";
  return "subsection Scene\n set Kind = consolidation\nend\n"
         "subsection Geometry\n set Upper right corner = 0.4, 0.4\n"
         " set Grid spacing dx = 0.02\nend\n"
         "subsection Material\n set Young's modulus E = 1e8\n"
         " set Poisson's ratio nu = 0.25\n set Biot coefficient alpha = 0.8\n"
         " set Permeability k_r = 1e-12\n set Storage model = given\n"
         " set Storage coefficient s_r = 1e-9\nend\n"
         "subsection Solid\n set Pore pressure force = " +
         pore_force +
         "\nend\n"
         "subsection Solid boundary conditions\n set Layer thickness = 0.12\n" +
         sides + "end\n" + extra;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log   = initlog();
  const double                     alpha = 0.8, S = 1e-9, eps = 1e-4;
  const double                     undrained = -2 * alpha * eps / S;
  for (const std::string force : {"peridynamic", "finite element"})
    {
      log << "pore-pressure force '" << force << "':" << std::endl;
      for (const double sign : {1., -1.})
        {
          const std::string value = std::to_string(sign * eps);
          const double      p =
            centre_pressure(square("  set Type = displacement\n  set Value = " +
                                     value + "*x; " + value + "*y",
                                   force,
                                   ""),
                            0.);
          log << "  " << (sign > 0 ? "expansion  " : "compression")
              << " eps = " << std::setw(6) << sign * eps
              << ": p/(-2 alpha eps/S) = " << std::fixed << std::setprecision(8)
              << p / (sign * undrained) << ", p "
              << (p < 0 ? "< 0 (lowered)" : "> 0 (raised)") << std::endl;
          log.unsetf(std::ios_base::floatfield);
        }
      const double p =
        centre_pressure(square("  set Type = fixed",
                               force,
                               "subsection Injection\n set Points = 0.2, 0.2\n"
                               " set Rates = 1e-6\nend\n"),
                        1.);
      log << "  injection at the centre, fixed skeleton: p "
          << (p > 0 ? "> 0 (raised)" : "<= 0 (WRONG)") << std::endl;
    }
}
