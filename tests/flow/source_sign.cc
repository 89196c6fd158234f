// Sign convention of the flow step: a positive injection rate raises the
// pressure, and with impermeable sides the stored fluid int s p equals the
// injected volume. Also checks that a pressure side lets the fluid out, with
// the consistent and the lumped storage matrix, and with each linear solver.
#include <hfpd/point_evaluator.h>

#include "../flow_setup.h"
#include "../tests.h"

using namespace dealii;

void
check(std::ofstream     &log,
      const std::string &right_side,
      const std::string &storage,
      const std::string &solver = "cg amg")
{
  const hfpd::Parameters &prm = parameters_from(
    "subsection Geometry\n set Upper right corner = 1, 1\n"
    " set Grid spacing dx = 0.05\nend\n"
    "subsection Material\n set Permeability k_r = 1e-12\n"
    " set Storage model = given\n set Storage coefficient s_r = 1e-9\nend\n"
    "subsection Injection\n set Points = 0.5, 0.5\n set Rates = 1e-3\nend\n"
    "subsection Flow boundary conditions\n subsection Right\n" +
    right_side +
    "\n end\nend\n"
    "subsection Time\n set Theta = 1\n set Storage matrix = " +
    storage + "\nend\nsubsection Linear solver\n set Type = " + solver +
    "\nend\n");
  FlowSetup               setup(prm);
  const auto             &flow     = setup.flow;
  const auto             &coupling = setup.coupling;
  hfpd::PointEvaluator<2> at(flow.dof_handler(),
                             {Point<2>(0.5, 0.5), Point<2>(0.05, 0.05)});
  double                  injected = 0, inflow = 0;
  for (unsigned int step = 0; step < 5; ++step)
    {
      const auto r = setup.flow.advance(step * 0.01, 0.01, coupling, step == 0);
      injected += r.injected;
      inflow += r.boundary_inflow;
    }
  const auto p = at.evaluate(flow.pressure());
  log << "right side '" << right_side << "', " << storage << " storage, "
      << solver << std::endl
      << "  p(source) > 0: " << (p[0] > 0 ? "yes" : "NO")
      << ", p(source) > p(corner) >= 0: "
      << (p[0] > p[1] && p[1] >= -1e-9 * p[0] ? "yes" : "NO") << std::endl
      << "  injected / (5 dt Q) = " << injected / 5e-5 << std::endl
      << "  boundary inflow / injected = " << inflow / injected << std::endl
      << "  stored / (injected + inflow) = "
      << flow.stored_volume(coupling) / (injected + inflow) << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  check(log, "set Type = flux", "consistent");
  check(log, "set Type = pressure", "consistent");
  check(log, "set Type = pressure", "lumped");
  check(log, "set Type = pressure", "consistent", "cg amg low memory");
  check(log, "set Type = pressure", "consistent", "direct");
}
