// The exact solution of Mandel's problem as hfpd evaluates it
// (MandelSolution, prm/mandel.prm's rock): the constants, the series at
// t -> 0+ against the undrained state (p = p_0 inside, eps_yy = -F (1 -
// nu_u)/(2 G a)), at t -> infinity against the drained one (p = 0, eps_yy =
// -F (1 - nu)/(2 G a)), the consolidation coefficient by both of the
// reference's formulas, and the Mandel-Cryer rise at the centre (its
// largest p/p_0 and when).
#include <deal.II/base/mpi.h>

#include <hfpd/verification/mandel_solution.h>

#include <cmath>

#include "../tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  const double                             E = 1e8, nu = 0.2, a = 1, F = 1e5;
  const hfpd::MandelSolution               exact(E, nu, 1., 1e-9, 1e-9, a, F);
  const double                             G  = E / (2 * (1 + nu));
  const double                             p0 = exact.initial_pressure();
  log << "B = " << exact.skempton_coefficient()
      << ", nu_u = " << exact.undrained_poissons_ratio() << ", p_0 = " << p0
      << " Pa" << std::endl;
  log << "c = " << exact.consolidation_coefficient()
      << " m^2/s; from B and nu_u: "
      << exact.consolidation_coefficient_from_skempton() << std::endl;
  const double t0 = 1e-5 * a * a / exact.consolidation_coefficient();
  log << "t = " << t0 << " s: p/p_0 at x/a = 0, 0.5, 0.9:";
  for (const double s : {0., 0.5, 0.9})
    log << " " << exact.pressure(s * a, t0) / p0;
  const double nu_u = exact.undrained_poissons_ratio();
  log << "; eps_yy / undrained = "
      << exact.vertical_strain(t0) / (-F * (1 - nu_u) / (2 * G * a))
      << std::endl;
  const double t1 = 10 * a * a / exact.consolidation_coefficient();
  log << "t = " << t1 << " s: p/p_0 at the centre " << std::setprecision(3)
      << exact.pressure(0, t1) / p0 << std::setprecision(6)
      << "; eps_yy / drained = "
      << exact.vertical_strain(t1) / (-F * (1 - nu) / (2 * G * a)) << std::endl;
  double peak = 0, when = 0;
  for (double t = 0.001; t < 5; t += 0.001)
    if (exact.pressure(0, t) > peak)
      {
        peak = exact.pressure(0, t);
        when = t;
      }
  log << "Mandel-Cryer: p/p_0 at the centre peaks at " << peak / p0
      << " at t = " << std::setprecision(3) << when << " s" << std::endl;
}
