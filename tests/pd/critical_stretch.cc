// Critical stretch from the fracture energy, with the factor pi of erratum
// E1 in plane strain: s_c = sqrt(5 pi Gc/(12 E delta)); 3D:
// sqrt(5 Gc/(6 E delta)). Against the values of physics.md section 2.
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/quasi_static_solver.h>

#include "../tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  struct Case
  {
    const char *name;
    int         dim;
    double      Gc, E, delta, expected;
  };
  const Case cases[] = {{"Ex. 3 mesh 1", 2, 2700, 210e9, 0.03, 7.490e-4},
                        {"Ex. 3 mesh 2", 2, 2700, 210e9, 0.015, 1.0592e-3},
                        {"Ex. 4", 2, 10, 14.4e9, 0.15, 7.78e-5},
                        {"Ex. 5/6", 2, 100, 1e8, 0.03, 6.61e-3},
                        {"3D, Ex. 3 material",
                         3,
                         2700,
                         210e9,
                         0.03,
                         std::sqrt(5 * 2700 / (6 * 210e9 * 0.03))}};
  for (const auto &c : cases)
    {
      const double s =
        hfpd::critical_stretch_from_fracture_energy(c.dim, c.Gc, c.E, c.delta);
      log << c.name << ": s_c = " << std::setprecision(5) << s
          << ", physics.md " << c.expected << ", relative difference "
          << std::setprecision(1) << std::scientific
          << std::abs(s / c.expected - 1) << std::defaultfloat
          << (std::abs(s / c.expected - 1) < 1e-3 ? " (agrees to its digits)" :
                                                    " (DIFFERS)")
          << std::endl;
    }
}
