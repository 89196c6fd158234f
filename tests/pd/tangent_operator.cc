// The matrix-free tangent (OsbTangentOperator, K v = -F(v)) against the
// assembled rows of K (OsbForceState::tangent_row with the dilatation
// terms) on a cracked plate with a fixed side: zero columns and diagonal
// rows at the frozen components, the halo's couplings across ranks
// included. Also the bond part B alone (the multigrid's matrix): symmetric,
// on the family pattern only, and stiffer than K in bulk for nu = 0.2,
// v^T K v < v^T B v for a uniform expansion.
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_tangent_operator.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include "../pd_setup.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  PdSetup<2>                       setup(cracked_plate() +
                   "subsection Material\n set Young's modulus E = 1e8\n"
                                         " set Poisson's ratio nu = 0.2\nend\n"
                                         "subsection Solid boundary conditions\n"
                                         " subsection Left\n  set Type = fixed\n end\nend\n");
  const auto                      &solid = *setup.solid;
  hfpd::QuasiStaticSolver<2>       qs(*setup.solid, setup.prm);
  const auto                      &forces = qs.force_state();
  const auto                      &frozen = qs.frozen();
  const std::size_t                n      = solid.n_local_nodes();
  const std::size_t                n_own  = solid.n_owned_nodes();
  const auto &owned_nodes = solid.node_dof_handler().locally_owned_dofs();
  const auto  first =
    owned_nodes.n_elements() ? owned_nodes.nth_index_in_set(0) : 0;
  IndexSet owned(2 * owned_nodes.size());
  owned.add_range(2 * first, 2 * (first + owned_nodes.n_elements()));

  // v from the positions, so that every rank knows its halo's values.
  const auto value = [&](const std::size_t k, const unsigned int c) {
    const auto &x = solid.position[k];
    return c == 0 ? std::sin(20 * x[0] + 3 * x[1]) :
                    std::cos(7 * x[0] - 11 * x[1]);
  };
  TrilinosWrappers::MPI::Vector v(owned, MPI_COMM_WORLD), Kv(v), diagonal(v);
  for (std::size_t i = 0; i < n_own; ++i)
    for (unsigned int c = 0; c < 2; ++c)
      {
        v[2 * solid.global_index[i] + c]        = value(i, c);
        diagonal[2 * solid.global_index[i] + c] = 3. + c;
      }
  v.compress(VectorOperation::insert);
  diagonal.compress(VectorOperation::insert);
  hfpd::OsbTangentOperator<2> op(qs);
  op.set_frozen_diagonal(diagonal);
  op.vmult(Kv, v);

  std::vector<std::int32_t> columns, slot(n, -1);
  std::vector<double>       blocks;
  double worst = 0, scale = 0, frozen_error = 0, asym = 0, K_bulk = 0,
         B_bulk         = 0;
  unsigned int n_frozen = 0, wide = 0; // wide: rows with non-family columns
  for (std::size_t i = 0; i < n_own; ++i)
    {
      forces.tangent_row(i, columns, blocks, slot);
      for (unsigned int r = 0; r < 2; ++r)
        {
          const double got = Kv[2 * solid.global_index[i] + r];
          if (frozen[2 * i + r])
            {
              ++n_frozen;
              frozen_error =
                std::max(frozen_error, std::abs(got - (3. + r) * value(i, r)));
              continue;
            }
          double expected = 0, bulk = 0;
          for (std::size_t s = 0; s < columns.size(); ++s)
            for (unsigned int e = 0; e < 2; ++e)
              {
                const double K = blocks[4 * s + 2 * r + e];
                if (!frozen[2 * columns[s] + e])
                  expected += K * value(columns[s], e);
                bulk += K * solid.position[columns[s]][e];
              }
          worst = std::max(worst, std::abs(got - expected));
          scale = std::max(scale, std::abs(expected));
          K_bulk += solid.position[i][r] * bulk;
        }
      // The bond part: the family only, and symmetric.
      forces.tangent_row(i, columns, blocks, slot, false);
      wide += columns.size() >
              solid.families().offsets[i + 1] - solid.families().offsets[i] + 1;
      for (std::size_t s = 0; s < columns.size(); ++s)
        {
          const std::size_t j = columns[s];
          for (unsigned int r = 0; r < 2; ++r)
            {
              double bulk = 0;
              for (unsigned int e = 0; e < 2; ++e)
                bulk += blocks[4 * s + 2 * r + e] * solid.position[j][e];
              B_bulk += solid.position[i][r] * bulk;
            }
          if (j >= n_own)
            continue;
          std::vector<std::int32_t> columns_j;
          std::vector<double>       blocks_j;
          forces.tangent_row(j, columns_j, blocks_j, slot, false);
          for (std::size_t t = 0; t < columns_j.size(); ++t)
            if (std::size_t(columns_j[t]) == i)
              for (unsigned int r = 0; r < 2; ++r)
                for (unsigned int e = 0; e < 2; ++e)
                  asym = std::max(asym,
                                  std::abs(blocks[4 * s + 2 * r + e] -
                                           blocks_j[4 * t + 2 * e + r]));
        }
    }
  worst        = Utilities::MPI::max(worst, MPI_COMM_WORLD);
  scale        = Utilities::MPI::max(scale, MPI_COMM_WORLD);
  frozen_error = Utilities::MPI::max(frozen_error, MPI_COMM_WORLD);
  asym         = Utilities::MPI::max(asym, MPI_COMM_WORLD);
  n_frozen     = Utilities::MPI::sum(n_frozen, MPI_COMM_WORLD);
  wide         = Utilities::MPI::sum(wide, MPI_COMM_WORLD);
  K_bulk       = Utilities::MPI::sum(K_bulk, MPI_COMM_WORLD);
  B_bulk       = Utilities::MPI::sum(B_bulk, MPI_COMM_WORLD);
  log << "frozen components: " << n_frozen << std::endl
      << "matrix-free K v against the assembled rows: max error / max |K v| "
      << (worst / scale < 1e-12 ? "< 1e-12" :
                                  "LARGE: " + std::to_string(worst / scale))
      << std::endl
      << "frozen rows give diagonal * v: "
      << (frozen_error < 1e-12 ? "yes" : "NO: " + std::to_string(frozen_error))
      << std::endl
      << "bond part: rows beyond the family: " << wide
      << ", symmetric: " << (asym / scale < 1e-12 ? "yes" : "NO") << std::endl
      << "uniform expansion x^T K x / x^T B x (free rows of K, all of B): "
      << std::setprecision(3) << K_bulk / B_bulk << std::endl;
}
