// Numerical trouble is reported, never continued: a CG that cannot reach
// its tolerance in the allowed iterations stops the step with a message
// that says which solver failed, when, and what to change.
#include "../flow_setup.h"
#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  const hfpd::Parameters          &prm =
    parameters_from("subsection Geometry\n set Grid spacing dx = 0.05\nend\n"
                    "subsection Flow boundary conditions\n subsection Left\n"
                    "  set Type = pressure\n  set Value = 1e6\n end\nend\n"
                    "subsection Linear solver\n set Maximum iterations = 1\n"
                    " set Relative tolerance = 1e-14\nend\n");
  FlowSetup setup(prm);
  try
    {
      setup.flow.advance(0., 0.01, setup.coupling, true);
      log << "no error: WRONG" << std::endl;
    }
  catch (const hfpd::NumericalError &e)
    {
      const std::string message = e.what();
      // The residual's digits depend on the machine's rounding; keep the rest.
      log << "refused: " << message.substr(0, message.find(": residual"))
          << " ... " << message.substr(message.find("; raise")) << std::endl;
    }
}
