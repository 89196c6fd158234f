#include <deal.II/base/mpi.h>

#include <hfpd/errors.h>
#include <hfpd/linear_algebra/sparse_direct_mumps.h>

#include <sstream>

namespace hfpd
{
  namespace
  {
    // INFOG(1) < 0 because the work space MUMPS estimated in the analysis
    // was too small (with 2x2 pivots it may need more).
    bool
    is_workspace_error(const int infog1)
    {
      return infog1 == -8 || infog1 == -9 || infog1 == -14 || infog1 == -15 ||
             infog1 == -17 || infog1 == -20;
    }

    // The few INFOG(1) values a user can act on (MUMPS user's guide,
    // section "Error diagnostics").
    std::string
    meaning(const int infog1)
    {
      if (infog1 == -5 || infog1 == -13)
        return "not enough memory";
      if (infog1 == -6 || infog1 == -10)
        return "the matrix is singular (a free body, a detached node, or "
               "a pressure no boundary condition fixes)";
      if (is_workspace_error(infog1))
        return "MUMPS' work space was too small even after enlarging it";
      return "see the MUMPS user's guide";
    }
  } // namespace

  SparseDirectMumps::SparseDirectMumps(const MPI_Comm comm,
                                       const Symmetry symmetry)
    : comm(comm)
    , id{}
  {
    id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(comm));
    id.par          = 1; // rank 0 works too
    id.sym          = symmetry == Symmetry::general ? 0 : 2;
    id.job          = -1;
    dmumps_c(&id);
    // No printing: errors come back through INFOG and are reported here.
    id.icntl[0] = -1;
    id.icntl[1] = -1;
    id.icntl[2] = -1;
    id.icntl[3] = 0;
    // Distributed assembled entries, centralised right-hand side and
    // solution (on rank 0).
    id.icntl[17] = 3;
    // AMD: on Ex. 1 it gives 6 % fewer factor entries than PORD, the
    // other ordering this MUMPS build has (no METIS or SCOTCH), and its
    // analysis is 6x faster.
    id.icntl[6] = 0;
  }

  SparseDirectMumps::~SparseDirectMumps()
  {
    id.job = -2;
    dmumps_c(&id);
  }

  void
  SparseDirectMumps::call(const int job, const std::string &what)
  {
    // Work space: MUMPS estimates it in the analysis; with 2x2 pivots it
    // may need more, and asks for it by INFOG(1) = -8/-9.
    for (unsigned int attempt = 0;; ++attempt)
      {
        id.job = job;
        dmumps_c(&id);
        const int error = id.infog[0];
        if (error >= 0)
          return;
        if (is_workspace_error(error) && attempt < 4)
          {
            id.icntl[13] = std::max(2 * id.icntl[13], 40);
            continue;
          }
        std::ostringstream s;
        s << "MUMPS " << what << " failed: INFOG(1) = " << error
          << ", INFOG(2) = " << id.infog[1] << " (" << meaning(error) << ").";
        throw NumericalError(s.str());
      }
  }

  void
  SparseDirectMumps::factorize(const types::global_dof_index n,
                               Entries                      &entries)
  {
    // The analysis (ordering, symbolic factorisation) is kept while the
    // entries' positions stay the same, as they do from one time step to
    // the next.
    bool same_pattern = analysed && id.n == static_cast<MUMPS_INT>(n) &&
                        rows.size() == entries.rows.size();
    rows.resize(entries.rows.size());
    columns.resize(entries.columns.size());
    for (std::size_t k = 0; k < rows.size(); ++k)
      {
        same_pattern = same_pattern && rows[k] == entries.rows[k] + 1 &&
                       columns[k] == entries.columns[k] + 1;
        rows[k]    = entries.rows[k] + 1;
        columns[k] = entries.columns[k] + 1;
      }
    // Every rank must take part in the analysis when any rank's pattern
    // changed.
    same_pattern = Utilities::MPI::min(same_pattern ? 1 : 0, comm) == 1;
    id.n         = static_cast<MUMPS_INT>(n);
    id.nnz_loc   = static_cast<MUMPS_INT8>(rows.size());
    id.irn_loc   = rows.data();
    id.jcn_loc   = columns.data();
    id.a_loc     = entries.values.data();
    if (!same_pattern)
      {
        call(1, "analysis");
        analysed = true;
      }
    call(2, "factorisation");
  }

  void
  SparseDirectMumps::solve(TrilinosWrappers::MPI::Vector       &x,
                           const TrilinosWrappers::MPI::Vector &b)
  {
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const int          mine    = static_cast<int>(b.locally_owned_size());
    counts.resize(n_ranks);
    offsets.assign(n_ranks, 0);
    MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    for (unsigned int r = 1; r < n_ranks; ++r)
      offsets[r] = offsets[r - 1] + counts[r - 1];
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
    gathered.resize(root ? b.size() : 0);
    // The owned range is contiguous and the ranks own it in order.
    MPI_Gatherv(b.begin(),
                mine,
                MPI_DOUBLE,
                gathered.data(),
                counts.data(),
                offsets.data(),
                MPI_DOUBLE,
                0,
                comm);
    id.rhs  = gathered.data();
    id.nrhs = 1;
    id.lrhs = static_cast<MUMPS_INT>(b.size());
    call(3, "solve");
    MPI_Scatterv(gathered.data(),
                 counts.data(),
                 offsets.data(),
                 MPI_DOUBLE,
                 x.begin(),
                 mine,
                 MPI_DOUBLE,
                 0,
                 comm);
  }

  long long
  SparseDirectMumps::factor_entries() const
  {
    // INFOG(29) is the exact count; INFOG(9) and (3) can overflow int.
    return id.infog[28] >= 0 ?
             id.infog[28] :
             -1000000LL * static_cast<long long>(id.infog[28]);
  }
} // namespace hfpd
