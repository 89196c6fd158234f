// hfpd: Newton's method on the linearised OSB tangent, CG + ML multigrid.
#ifndef hfpd_newton_amg_solver_h
#define hfpd_newton_amg_solver_h

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/peridynamics/multigrid_reuse_monitor.h>
#include <hfpd/peridynamics/osb_tangent_operator.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// The tangent K = -dF/du couples nodes up to 2 delta apart (the
  /// dilatation of each neighbour). It is assembled into a Trilinos matrix
  /// on the displacement DoFs dim g + d (g the node's Q1 DoF index: the Q1
  /// vector field with its components interleaved), with identity rows and
  /// zero columns at the frozen components, and solved by CG with ML
  /// smoothed aggregation given the rigid-body modes (translations and
  /// rotations), as physics.md section 3 says. The pattern is built once
  /// (broken bonds included) and again when the PD zone grows; values and
  /// the multigrid hierarchy are rebuilt only when the tangent changes
  /// (bonds broke, the zone grew), at the first Newton step after it; with
  /// a 'Solid/Multigrid reuse' that keeps it, only once the kept hierarchy
  /// has become too slow or the step ends (MultigridReuseMonitor).
  ///
  /// With 'Solid/Newton operator = matrix free' the CG applies K through
  /// the force state (OsbTangentOperator) and the matrix holds only K's
  /// bond part, on the delta-wide family pattern, to build the multigrid:
  /// the V-cycle and its set-up then work on a seventh of the entries.
  template <int dim>
  class NewtonAmgSolver
  {
  public:
    explicit NewtonAmgSolver(QuasiStaticSolver<dim> &problem);
    ~NewtonAmgSolver();

    /// Newton steps from @p u until |r| <= tolerance * @p scale. With a
    /// @p reduction in (0, 1): one Newton step at most, whose CG stops once
    /// it has cut |r| by that factor (or reached the tolerance), for the
    /// inexact inner solves of a coupling iteration.
    SolidSolveResult
    solve(std::vector<double> &u,
          const double         scale,
          const unsigned int   step,
          const double         t,
          const double         reduction = 0);

    /// Bytes held by the matrix and the multigrid hierarchy on this rank.
    std::size_t
    memory_consumption() const;

  private:
    void
    make_pattern();
    void
    assemble();
    void
    build_preconditioner();
    /// assemble() and build_preconditioner() for the current tangent,
    /// counted in @p result.
    void
    set_up(SolidSolveResult &result);
    /// The matrix the multigrid is built on: condensed or matrix.
    const TrilinosWrappers::SparseMatrix &
    system_matrix() const;

    QuasiStaticSolver<dim>                  &problem;
    const bool                               matrix_free;
    std::unique_ptr<OsbTangentOperator<dim>> tangent;
    IndexSet                                 owned_dofs;
    TrilinosWrappers::SparseMatrix           matrix;
    /// On a graded mesh: P^T matrix P (the hanging vertices' rows and
    /// columns to their parents'), which the multigrid is built on (and,
    /// with the assembled tangent, the operator), and P itself (built with
    /// the pattern).
    TrilinosWrappers::SparseMatrix                     condensed, prolongation;
    std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
    unsigned int amg_revision = 0; // the tangent revision amg is built for
    MultigridReuseMonitor reuse;
    std::vector<double>   null_space;
    /// Column of DoF dim k + d (k a local node) in the matrix's local
    /// column numbering, -1 where node k couples to no owned node.
    std::vector<int> local_column;
    /// QuasiStaticSolver::zone_revision() of the pattern (invalid: none
    /// built yet).
    unsigned int pattern_zone_revision = numbers::invalid_unsigned_int;
  };
} // namespace hfpd

#endif
