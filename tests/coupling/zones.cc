// Zones and the linear interpolation of paper Eqs. 2.2.4-2.2.6: damage
// phi <= c1 is reservoir, phi >= c2 fracture, in between the properties
// are chi_r p_r + chi_f p_f with chi_f = (phi - c1)/(c2 - c1).
#include <hfpd/coupling/damage_permeability_coupling.h>

#include "../tests.h"

using Coupling = hfpd::DamagePermeabilityCoupling<2>;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  const hfpd::Parameters                  &prm = parameters_from(
    "subsection Material\n set Biot coefficient alpha = 0.8\n"
                     " set Porosity n_r = 0.2\n set Permeability k_r = 1e-15\n"
                     " set Fluid bulk modulus K_w = 2e9\n set Young's modulus E = 3e9\n"
                     " set Poisson's ratio nu = 0.25\nend\n"
                     "subsection Fracture flow\n set Aperture a = 1e-4\nend\n");
  const Coupling coupling(prm);
  const double   k_f = 1e-8 / 12., s_f = 1. / 2e9;
  // Eq. 2.2.2 with E8: K = E/(3(1 - 2 nu)) = 2e9.
  const double s_r = (0.8 - 0.2) * (1 - 0.8) / 2e9 + 0.2 / 2e9;
  log << "reservoir storage s_r / expected = "
      << coupling.reservoir().storage / s_r << std::endl;
  const char *names[] = {"reservoir", "transition", "fracture"};
  for (const double phi : {0.0, 0.1, 0.2, 0.25, 0.275, 0.3, 0.35, 0.5})
    {
      const auto   p     = coupling.properties(phi, 1e-4, 0.01);
      const double chi_f = phi <= 0.2  ? 0 :
                           phi >= 0.35 ? 1 :
                                         (phi - 0.2) / 0.15;
      const double k     = (1 - chi_f) * 1e-15 + chi_f * k_f;
      const double s     = (1 - chi_f) * s_r + chi_f * s_f;
      const double alpha = (1 - chi_f) * 0.8 + chi_f;
      const double n     = (1 - chi_f) * 0.2 + chi_f;
      log << "phi = " << phi << ": " << names[int(p.zone)]
          << ", chi_f = " << p.chi_f
          << ", k/k_expected = " << p.permeability / k
          << ", s/s_expected = " << p.storage / s
          << ", alpha/expected = " << p.biot / alpha
          << ", n/expected = " << p.porosity / n << std::endl;
    }
}
