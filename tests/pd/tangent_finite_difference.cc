// The tangent K = -dF/du against finite differences of the force, on a
// plate with a crack (broken bonds) and free edges, where the dilatation
// terms that couple nodes 2 delta apart matter. For a few columns k:
// max_i |K_ik + (F(u + h e_k) - F(u))_i/h| over max |K_ik|; and the
// symmetry of K. The force is linear (small displacements), so the
// difference quotient is exact up to round-off.
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_force_state.h>

#include <map>

#include "../pd_setup.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  PdSetup<2>                       setup(cracked_plate());
  const auto                      &solid = *setup.solid;
  hfpd::OsbForceState<2>           forces(solid, 210e9, 0.3);
  const std::size_t                n = solid.n_local_nodes();
  std::vector<double>              u(2 * n), theta, f0, f1;
  for (std::size_t k = 0; k < n; ++k)
    {
      const auto &x = solid.position[k];
      u[2 * k]      = 1e-4 * std::sin(20 * x[0] + 3 * x[1]);
      u[2 * k + 1]  = 1e-4 * std::cos(7 * x[0] - 11 * x[1]);
    }
  forces.dilatation(u, theta);
  forces.internal_force(u, theta, f0);

  // All rows of K, as (row node, column node) -> block.
  std::map<std::pair<std::size_t, std::size_t>, std::array<double, 4>> K;
  std::vector<std::int32_t> columns, slot(n, -1);
  std::vector<double>       blocks;
  double                    K_max = 0;
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    {
      forces.tangent_row(i, columns, blocks, slot);
      for (std::size_t s = 0; s < columns.size(); ++s)
        {
          std::array<double, 4> b;
          for (unsigned int e = 0; e < 4; ++e)
            {
              b[e]  = blocks[4 * s + e];
              K_max = std::max(K_max, std::abs(b[e]));
            }
          K[{i, std::size_t(columns[s])}] = b;
        }
    }
  const double h     = 1e-7;
  double       worst = 0;
  for (const std::size_t k : {std::size_t(0), n / 3, n / 2, 2 * n / 3, n - 1})
    for (unsigned int c = 0; c < 2; ++c)
      {
        auto v = u;
        v[2 * k + c] += h;
        forces.dilatation(v, theta);
        forces.internal_force(v, theta, f1);
        for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
          for (unsigned int r = 0; r < 2; ++r)
            {
              const double fd = -(f1[2 * i + r] - f0[2 * i + r]) / h;
              const auto   it = K.find({i, k});
              const double Kv = it == K.end() ? 0. : it->second[2 * r + c];
              worst           = std::max(worst, std::abs(Kv - fd));
            }
      }
  double asym = 0;
  for (const auto &[ij, b] : K)
    {
      const auto it = K.find({ij.second, ij.first});
      if (it == K.end())
        continue;
      for (unsigned int r = 0; r < 2; ++r)
        for (unsigned int c = 0; c < 2; ++c)
          asym = std::max(asym, std::abs(b[2 * r + c] - it->second[2 * c + r]));
    }
  log << "tangent vs finite differences (10 columns, cracked plate): "
      << "max |K - K_fd|/max |K| "
      << (worst / K_max < 1e-6 ? "< 1e-6" :
                                 "LARGE: " + std::to_string(worst / K_max))
      << std::endl
      << "symmetry: max |K_ij - K_ji^T|/max |K| "
      << (asym / K_max < 1e-12 ? "< 1e-12" :
                                 "LARGE: " + std::to_string(asym / K_max))
      << std::endl;
}
