// The exact solution of paper Ex. 1 (Eqs. 4.1-4.2 with errata E6, E7) as
// hfpd evaluates it, against the reference table of physics.md section 4:
// p/P0 at x = 0.1, 0.25, 0.5, 0.75, 1 L and the top settlement u(0)/(aP0L)
// at t = 20..100 s, and the constants b, v, c.
#include <hfpd/verification/one_dimensional_consolidation.h>

#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  const hfpd::Parameters          &prm = parameters_from(
    "subsection Scene\n set Kind = consolidation\nend\n"
             "subsection Geometry\n set Upper right corner = 10, 1\n"
             " set Grid spacing dx = 0.5\nend\n"
             "subsection Material\n set Young's modulus E = 1e8\n"
             " set Poisson's ratio nu = 0\n set Biot coefficient alpha = 0.5\n"
             " set Permeability k_r = 1e-12\n set Fluid viscosity mu_w = 1e-3\n"
             " set Storage model = given\n"
             " set Storage coefficient s_r = 1.65016501650165e-10\nend\n"
             "subsection Flow boundary conditions\n subsection Left\n"
             "  set Type = pressure\n end\nend\n"
             "subsection Solid boundary conditions\n subsection Left\n"
             "  set Type = traction\n  set Value = 1e5; 0\n end\n"
             " subsection Right\n  set Type = fixed\n end\nend\n");
  hfpd::Scene<2>                             scene(prm);
  const hfpd::OneDimensionalConsolidation<2> exact(scene, prm);
  log << std::setprecision(6) << "b = " << exact.undrained_compressibility()
      << ", v = " << exact.undrained_pressure_ratio()
      << ", c = " << exact.consolidation_coefficient() << std::endl;
  const double table[5][5]   = {{0.3821, 0.9029, 1.5066, 1.7746, 1.8392},
                                {0.2710, 0.6575, 1.1864, 1.5130, 1.6211},
                                {0.2169, 0.5295, 0.9730, 1.2643, 1.3653},
                                {0.1786, 0.4368, 0.8061, 1.0519, 1.1379},
                                {0.1481, 0.3624, 0.6694, 0.8743, 0.9462}};
  const double settlement[6] = {0.0619, 0.3519, 0.4719, 0.5631, 0.6374, 0.6987};
  const double x[5]          = {0.1, 0.25, 0.5, 0.75, 1.0};
  double       p_error = 0, u_error = 0;
  for (unsigned int k = 0; k < 5; ++k)
    {
      const double t = 20. * (k + 1);
      log << "t = " << std::setw(3) << t << " s: p/P0 =";
      for (unsigned int i = 0; i < 5; ++i)
        {
          const double p = exact.pressure_ratio(x[i] * 10, t);
          log << " " << std::fixed << std::setprecision(4) << p;
          p_error = std::max(p_error, std::abs(p - table[k][i]));
        }
      const double u = exact.settlement_ratio(0, t);
      log << "; u(0)/(aP0L) = " << u << std::endl;
      log.unsetf(std::ios_base::floatfield);
      u_error = std::max(u_error, std::abs(u - settlement[k + 1]));
    }
  u_error =
    std::max(u_error, std::abs(exact.settlement_ratio(0, 0) - settlement[0]));
  log << "max deviation from the table (4 decimals): p/P0 "
      << (p_error <= 5.1e-5 ? "<= 5e-5" : "LARGE") << ", settlement "
      << (u_error <= 5.1e-5 ? "<= 5e-5" : "LARGE") << std::endl;
}
