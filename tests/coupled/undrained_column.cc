// The undrained limit of equal-order Q1 u-p (hfpd issue 19, point 4): a
// column 5 m x 1 m with zero storage and alpha = 1, loaded by a sudden
// compressive traction P0 on its drained Left side (the set-up of paper
// Ex. 1 otherwise). At t = 0+ (the dt = 0 step) no fluid has moved: the
// skeleton cannot change its volume, and p = P0 everywhere but on the
// drained face. Without a pressure stabilisation the discrete system
// misses the checkerboard mode of p; with 'Rodrigo et al. 2016' it is
// restored. Printed for both pore-pressure forces, with and without it:
// p/P0 at the first 11 nodes of the central axis, the extremes of p/P0
// over the axis' interior nodes (x >= dx), whether p grows monotonically
// from the drained face and from where on it equals P0 (within 1e-3).
#include <hfpd/coupled/monolithic_coupled_step.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/point_evaluator.h>

#include "../flow_setup.h"
#include "../tests.h"

using namespace dealii;

std::vector<double>
undrained_axis(const std::string &pore_force, const std::string &stabilisation)
{
  const hfpd::Parameters &prm = parameters_from(
    "subsection Scene\n set Kind = consolidation\nend\n"
    "subsection Geometry\n set Upper right corner = 5, 1\n"
    " set Grid spacing dx = 0.1\nend\n"
    "subsection Material\n set Young's modulus E = 1e8\n"
    " set Poisson's ratio nu = 0\n set Biot coefficient alpha = 1\n"
    " set Permeability k_r = 1e-12\n set Storage model = given\n"
    " set Storage coefficient s_r = 0\nend\n"
    "subsection Flow boundary conditions\n subsection Left\n"
    "  set Type = pressure\n end\nend\n"
    "subsection Solid boundary conditions\n subsection Left\n"
    "  set Type = traction\n  set Value = 1e5; 0\n end\n"
    " subsection Right\n  set Type = fixed\n end\n"
    " subsection Bottom\n  set Type = roller\n end\n"
    " subsection Top\n  set Type = roller\n end\nend\n"
    "subsection Solid\n set Pore pressure force = " +
    pore_force +
    "\nend\n"
    "subsection Flow\n set Pressure stabilisation = " +
    stabilisation + "\nend\n");
  FlowSetup                 f(prm);
  hfpd::DarcyFlow<2>       &flow = f.flow;
  hfpd::PeridynamicSolid<2> solid(f.scene, flow.dof_handler(), MPI_COMM_WORLD);
  solid.setup(true);
  hfpd::QuasiStaticSolver<2>     quasi_static(solid, prm);
  hfpd::MonolithicCoupledStep<2> step(flow, quasi_static, prm);
  step.advance(0., 0., f.coupling, true, 0);
  std::vector<Point<2>> axis;
  for (unsigned int i = 0; i <= 50; ++i)
    axis.emplace_back(0.1 * i, 0.5);
  const hfpd::PointEvaluator<2> evaluator(flow.dof_handler(), axis);
  std::vector<double>           p = evaluator.evaluate(flow.pressure());
  for (double &value : p)
    value /= 1e5;
  return p;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  for (const std::string force : {"finite element", "peridynamic"})
    for (const std::string stabilisation : {"none", "Rodrigo et al. 2016"})
      {
        const std::vector<double> p = undrained_axis(force, stabilisation);
        log << "pore force '" << force << "', stabilisation '" << stabilisation
            << "':" << std::endl
            << "  p/P0 at x = 0, 0.1, ..., 1.0:" << std::fixed
            << std::setprecision(4);
        for (unsigned int i = 0; i <= 10; ++i)
          log << " " << p[i];
        double       low = 1e300, high = -1e300, error = 0;
        bool         monotone = true;
        unsigned int settled  = p.size(); // from here on |p/P0 - 1| <= 1e-3
        for (unsigned int i = 1; i < p.size(); ++i)
          {
            low      = std::min(low, p[i]);
            high     = std::max(high, p[i]);
            error    = std::max(error, std::abs(p[i] - 1));
            monotone = monotone && p[i] >= p[i - 1] - 1e-3;
            if (std::abs(p[i] - 1) > 1e-3)
              settled = p.size();
            else if (settled == p.size())
              settled = i;
          }
        log << std::endl
            << "  interior (x >= dx): min " << low << ", max " << high
            << ", max |p/P0 - 1| = " << error << std::endl
            << "  monotone from the drained face: " << (monotone ? "yes" : "no")
            << "; p = P0 (1e-3) ";
        if (settled < p.size())
          log << "from x = " << std::setprecision(1) << 0.1 * settled << " m on"
              << std::endl;
        else
          log << "nowhere" << std::endl;
        log.unsetf(std::ios_base::floatfield);
      }
}
