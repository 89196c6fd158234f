// hfpd: a sparse direct solver for small coupled systems, MUMPS called
// directly (its C interface, the library Trilinos' Amesos and PETSc use).
//
// Why not Amesos_Mumps through TrilinosWrappers::SolverDirect: that path
// always factorises as unsymmetric (LU). The consolidation system in its
// work-conjugate form is symmetric indefinite, and MUMPS' LDL^T then
// stores a quarter of the LU's entries (3.7M against 14.9M on Ex. 1); a
// factor that is read 100 times is worth keeping small (doc/benchmarks.md
// section 4).
//
// Each rank gives the entries of its own rows as (row, column, value)
// with global 0-based indices (MUMPS' distributed assembled input);
// symmetric: the lower triangle only, row >= column. The right-hand side
// and the solution are Trilinos vectors whose owned ranges are contiguous
// (the interleaved u-p numbering); they are gathered on rank 0 for the
// solve and the solution is scattered back.
#ifndef hfpd_sparse_direct_mumps_h
#define hfpd_sparse_direct_mumps_h

#include <deal.II/base/types.h>
#include <deal.II/lac/trilinos_vector.h>

#include <dmumps_c.h>
#include <mpi.h>
#include <string>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  class SparseDirectMumps
  {
  public:
    enum class Symmetry
    {
      general,              // LU
      symmetric_indefinite, // LDL^T with 2x2 pivots
    };

    /// The rows of one rank: the owned rows' entries.
    struct Entries
    {
      std::vector<MUMPS_INT> rows, columns; // global, 0-based
      std::vector<double>    values;
      void
      clear()
      {
        rows.clear();
        columns.clear();
        values.clear();
      }
      void
      add(const types::global_dof_index row,
          const types::global_dof_index column,
          const double                  value)
      {
        rows.push_back(static_cast<MUMPS_INT>(row));
        columns.push_back(static_cast<MUMPS_INT>(column));
        values.push_back(value);
      }
    };

    SparseDirectMumps(const MPI_Comm comm, const Symmetry symmetry);
    ~SparseDirectMumps();
    SparseDirectMumps(const SparseDirectMumps &) = delete;
    SparseDirectMumps &
    operator=(const SparseDirectMumps &) = delete;

    /// Factorise the n x n matrix of @p entries (this rank's), after an
    /// analysis when the entries' positions differ from the last call's.
    /// MUMPS reads the values in place until the next call. Throws
    /// NumericalError with MUMPS' INFOG(1), INFOG(2) and what they mean,
    /// e.g. for a singular matrix.
    void
    factorize(const types::global_dof_index n, Entries &entries);

    /// Solve A x = b with the last factorisation.
    void
    solve(TrilinosWrappers::MPI::Vector       &x,
          const TrilinosWrappers::MPI::Vector &b);

    /// Entries in the factors, over all ranks (INFOG(29)).
    long long
    factor_entries() const;

  private:
    void
    call(const int job, const std::string &what);

    MPI_Comm            comm;
    DMUMPS_STRUC_C      id;
    bool                analysed = false;
    std::vector<int>    counts, offsets; // owned sizes of the rank's rows
    std::vector<double> gathered;
    /// MUMPS keeps pointers to these (1-based copies of the entries).
    std::vector<MUMPS_INT> rows, columns;
  };
} // namespace hfpd

#endif
