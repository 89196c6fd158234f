// The force of one stretched bond against a hand value. Every node is at
// rest except node j, the right-hand neighbour of an interior node i, which
// moves by eta = 1e-6 m along the bond. The test recomputes F_i from the
// textbook plane-strain form of Le et al. (physics.md section 2):
//   t_ij = 2 (kappa + mu/3) theta_i w |xi|/m_i + 8 mu w (e - theta_i
//   |xi|/2)/m_i, theta_i = (2/m_i) sum_j w |xi| e V_j,  F_i = V_i sum_j (t_ij +
//   t_ji) M V_j,
// with kappa = E/(3(1 - 2 nu)) the 3D bulk modulus and e the linearised
// extension, in plain loops over every node's family, and compares it with
// hfpd's OsbForceState (which uses the equivalent b, c form).
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_force_state.h>

#include "../pd_setup.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  PdSetup<2>                       setup(square_box(0.2, 0.02));
  const auto                      &solid = *setup.solid;
  const double                     E = 210e9, nu = 0.3;
  hfpd::OsbForceState<2>           forces(solid, E, nu);
  const long                       i = setup.owned_node_at(Point<2>(0.1, 0.1));
  const long                       j = setup.owned_node_at(Point<2>(0.12, 0.1));
  if (i < 0 || j < 0)
    return 0; // another rank owns them (this test runs on one rank)
  const double        eta = 1e-6;
  std::vector<double> u(2 * solid.n_local_nodes(), 0.), theta, f;
  u[2 * j] = eta;
  forces.dilatation(u, theta);
  forces.internal_force(u, theta, f);

  // The hand computation.
  const double kappa = E / (3 * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const auto  &bonds     = solid.families();
  const auto   extension = [&](const std::size_t a, const std::size_t b) {
    Tensor<1, 2> xi = solid.position[b] - solid.position[a];
    return (xi / xi.norm()) *
           Tensor<1, 2>({u[2 * b] - u[2 * a], u[2 * b + 1] - u[2 * a + 1]});
  };
  std::vector<double> m(solid.n_family_nodes()), th(solid.n_family_nodes());
  for (std::size_t a = 0; a < m.size(); ++a)
    for (auto k = bonds.offsets[a]; k < bonds.offsets[a + 1]; ++k)
      {
        const double r = solid.bond_length(a, k);
        m[a] += bonds.weighted_volume[k] * r * r;
        th[a] +=
          2 * bonds.weighted_volume[k] * r * extension(a, bonds.neighbour[k]);
      }
  for (std::size_t a = 0; a < m.size(); ++a)
    th[a] /= m[a];
  const auto t = [&](const std::size_t a, const std::size_t b, const double r) {
    const double w = std::exp(-r * r / (0.06 * 0.06));
    const double e = extension(a, b);
    return 2 * (kappa + mu / 3) * th[a] * w * r / m[a] +
           8 * mu * w * (e - th[a] * r / 2) / m[a];
  };
  Tensor<1, 2> hand;
  for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
    {
      const std::size_t b  = bonds.neighbour[k];
      const double      r  = solid.bond_length(i, k);
      Tensor<1, 2>      xi = solid.position[b] - solid.position[i];
      hand += (t(i, b, r) + t(b, i, r)) * (xi / r) * solid.volume[b];
    }
  hand *= solid.volume[i];

  log << "one bond stretched by eta = 1e-6 m (s = 5e-5): F_i = (" << f[2 * i]
      << ", " << f[2 * i + 1] << ") N/m, hand value (" << hand[0] << ", "
      << (std::abs(hand[1]) < 1e-9 ? 0. : hand[1]) << ")" << std::endl;
  log << "relative difference "
      << (std::abs(f[2 * i] - hand[0]) / std::abs(hand[0]) < 1e-12 ? "< 1e-12" :
                                                                     "LARGE")
      << "; F_i points along the bond (towards j): "
      << (f[2 * i] > 0 ? "yes" : "no") << std::endl;
}
