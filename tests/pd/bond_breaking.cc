// Exactly the expected bonds break for a prescribed stretch. A uniform
// strain eps_xx = 1e-3 stretches the bond along the unit vector n by
// s(n) = sqrt(1 + (2 eps + eps^2) n_x^2) - 1. With s_c = 0.6e-3 the bonds
// with s(n) > s_c break, and only those; a second call breaks nothing more
// (irreversible, no double counting). Checked for every owned interior node
// against a count from the lattice offsets alone; prints the same on one
// and two ranks.
#include <deal.II/base/mpi.h>

#include "../pd_setup.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  PdSetup<2>                       setup(square_box(0.4, 0.02));
  auto                            &solid = *setup.solid;
  const double                     eps = 1e-3, s_c = 0.6e-3, dx = 0.02;
  std::vector<double>              u(2 * solid.n_local_nodes(), 0.);
  for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
    u[2 * k] = eps * solid.position[k][0];

  // Expected broken bonds of a node with a full family: lattice offsets
  // (a, b) dx with a^2 + b^2 <= 9.
  unsigned int expected_per_node = 0;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      if ((a || b) && a * a + b * b <= 9)
        {
          const double nx2 = double(a * a) / (a * a + b * b);
          if (std::sqrt(1 + (2 * eps + eps * eps) * nx2) - 1 > s_c)
            ++expected_per_node;
        }
  const auto broken_first = solid.break_bonds(u, s_c);
  const auto broken_again = solid.break_bonds(u, s_c);

  const auto  &bonds      = solid.families();
  unsigned int n_interior = 0, n_wrong = 0;
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    {
      if (bonds.family_size(i) != 28)
        continue; // a boundary node: fewer bonds
      ++n_interior;
      unsigned int n = 0;
      for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
        n += bonds.broken[k];
      n_wrong += (n != expected_per_node);
    }
  n_interior = Utilities::MPI::sum(n_interior, MPI_COMM_WORLD);
  n_wrong    = Utilities::MPI::sum(n_wrong, MPI_COMM_WORLD);
  log << "eps_xx = 1e-3, s_c = 6e-4: " << expected_per_node
      << " of 28 bonds per interior node must break (those within "
      << "acos(sqrt(0.6)) = 39.2 deg of x)" << std::endl
      << "interior nodes " << n_interior << ", with a different count "
      << n_wrong << std::endl
      << "bonds broken in total " << broken_first << ", on a second call "
      << broken_again << std::endl;
  (void)dx;
}
