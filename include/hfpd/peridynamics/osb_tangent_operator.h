// hfpd: the OSB tangent applied without a matrix, through the force state.
#ifndef hfpd_osb_tangent_operator_h
#define hfpd_osb_tangent_operator_h

#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/peridynamics/quasi_static_solver.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// K v = -F_int(v) for the linearised OSB force state, which is linear in
  /// u: one halo exchange and the two bond loops of a force evaluation
  /// (about 2.5 ms per product at 40,804 nodes on 2 ranks), instead of a
  /// product with the assembled 2-delta-wide tangent (about 226 entries per
  /// row in 2D at m = 3, five times the bytes). Like the assembled matrix,
  /// frozen components have zero columns and a diagonal row, here with the
  /// given @p frozen_diagonal so that the preconditioner built with the same
  /// rows sees a unit ratio there.
  ///
  /// Vectors are on the displacement DoFs dim g + d of NewtonAmgSolver
  /// (g the node's Q1 DoF index), owned entries only.
  template <int dim>
  class OsbTangentOperator
  {
  public:
    explicit OsbTangentOperator(const QuasiStaticSolver<dim> &problem);

    /// The diagonal used on the frozen rows (owned entries; the others are
    /// not read).
    void
    set_frozen_diagonal(const TrilinosWrappers::MPI::Vector &diagonal);

    void
    vmult(TrilinosWrappers::MPI::Vector       &dst,
          const TrilinosWrappers::MPI::Vector &src) const;

  private:
    const QuasiStaticSolver<dim> &problem;
    TrilinosWrappers::MPI::Vector frozen_diagonal;
    /// Row of each owned node's first component in the vectors' local
    /// storage: dim (g - first owned g).
    std::vector<std::size_t>    row;
    mutable std::vector<double> v, theta, force; // scratch
  };
} // namespace hfpd

#endif
