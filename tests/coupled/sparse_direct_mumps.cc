// SparseDirectMumps, the direct solver of the consolidation scene: a
// symmetric indefinite saddle-point system (an SPD block and a constraint
// block, like the u-p system) solved as LDL^T from its lower triangle and as
// LU from all entries, against a known solution; the analysis kept when the
// entries' positions stay the same; a singular matrix reported, not solved.
// Rows are split over the ranks in contiguous ranges, as in the u-p system.
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <hfpd/errors.h>
#include <hfpd/linear_algebra/sparse_direct_mumps.h>

#include <cmath>
#include <string>

#include "../tests.h"

using namespace dealii;
using hfpd::SparseDirectMumps;

namespace
{
  constexpr unsigned int n_u = 20, n_p = 10, n = n_u + n_p;

  // The entries of row i: A = tridiag(-1, 2.5 + shift, -1) on the first
  // n_u unknowns, B with B(k, 2k) = 1, and -0.1 on the p diagonal.
  template <typename Visit>
  void
  row(const unsigned int i, const double shift, const Visit &visit)
  {
    if (i < n_u)
      {
        if (i > 0)
          visit(i - 1, -1.);
        visit(i, 2.5 + shift);
        if (i + 1 < n_u)
          visit(i + 1, -1.);
        if (i % 2 == 0)
          visit(n_u + i / 2, 1.);
      }
    else
      {
        visit(2 * (i - n_u), 1.);
        visit(i, -0.1);
      }
  }

  double
  solve_error(SparseDirectMumps &solver,
              const bool         lower_only,
              const double       shift,
              const IndexSet    &owned)
  {
    SparseDirectMumps::Entries    entries;
    TrilinosWrappers::MPI::Vector b(owned, MPI_COMM_WORLD),
      x(owned, MPI_COMM_WORLD);
    for (const auto i : owned)
      {
        double bi = 0;
        row(i, shift, [&](const unsigned int j, const double a) {
          bi += a * (j + 1.);
          if (!lower_only || j <= i)
            entries.add(i, j, a);
        });
        b[i] = bi;
      }
    b.compress(VectorOperation::insert);
    solver.factorize(n, entries);
    solver.solve(x, b);
    double error = 0;
    for (const auto i : owned)
      error = std::max(error, std::abs(x[i] - (i + 1.)));
    return Utilities::MPI::max(error, MPI_COMM_WORLD);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  const auto owned = Utilities::create_evenly_distributed_partitioning(
    Utilities::MPI::this_mpi_process(MPI_COMM_WORLD),
    Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD),
    n);

  SparseDirectMumps ldlt(MPI_COMM_WORLD,
                         SparseDirectMumps::Symmetry::symmetric_indefinite);
  SparseDirectMumps lu(MPI_COMM_WORLD, SparseDirectMumps::Symmetry::general);
  const double      e1 = solve_error(ldlt, true, 0., owned);
  // Same positions, new values: the analysis is kept.
  const double e2 = solve_error(ldlt, true, 1., owned);
  const double e3 = solve_error(lu, false, 0., owned);
  log << "LDL^T from the lower triangle: max error "
      << (e1 < 1e-12 ? "< 1e-12" : "TOO LARGE")
      << "; new values, same analysis: "
      << (e2 < 1e-12 ? "< 1e-12" : "TOO LARGE")
      << "\nLU from all entries: max error "
      << (e3 < 1e-12 ? "< 1e-12" : "TOO LARGE")
      << "\nLDL^T factor entries > 0: "
      << (ldlt.factor_entries() > 0 ? "yes" : "no") << std::endl;

  // A zero row and column (unknown 3 coupled to nothing): singular.
  SparseDirectMumps          singular(MPI_COMM_WORLD,
                             SparseDirectMumps::Symmetry::symmetric_indefinite);
  SparseDirectMumps::Entries entries;
  for (const auto i : owned)
    row(i, 0., [&](const unsigned int j, const double a) {
      if (j <= i && i != 3 && j != 3)
        entries.add(i, j, a);
    });
  try
    {
      singular.factorize(n, entries);
      log << "singular matrix: factorised (WRONG)" << std::endl;
    }
  catch (const hfpd::NumericalError &e)
    {
      // INFOG(2) (where the elimination stopped) depends on the ranks.
      const std::string m = e.what();
      log << "singular matrix: " << m.substr(0, m.find(", INFOG(2)"))
          << m.substr(m.find(" (")) << std::endl;
    }
}
