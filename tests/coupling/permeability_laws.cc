// The two permeability laws: the cubic law k_f = a^2/12 and the smeared
// cubic law k_f = a^3/(12 h), whose transmissivity k_f h is a^3/12 for any
// element width h.
#include <hfpd/coupling/permeability_law.h>

#include "../tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  const auto cubic = hfpd::PermeabilityLaw::create("cubic law");
  const auto smeared =
    hfpd::PermeabilityLaw::create("cubic law per element width");
  for (const double a : {3e-5, 1e-4})
    for (const double h : {0.005, 0.01})
      {
        const double t_exact = a * a * a / 12.;
        log << "a = " << a << ", h = " << h << ": cubic k_f/(a^2/12) = "
            << cubic->permeability(a, h) / (a * a / 12.)
            << ", smeared k_f h/(a^3/12) = "
            << smeared->permeability(a, h) * h / t_exact << std::endl;
      }
  try
    {
      hfpd::PermeabilityLaw::create("quadratic law");
    }
  catch (const hfpd::InputError &e)
    {
      log << "unknown law refused: " << e.what() << std::endl;
    }
}
