// hfpd: the hanging-node constraints of a graded mesh on vectors with c
// unknowns per Q1 vertex in the interleaved numbering c g + k. The
// conforming space is x = P x_free with x_h = sum_a w_ha x_a on each hanging
// vertex h (a its parents, deal.II's hanging-node lines), and a Galerkin
// system's equations are P^T r = 0: each hanging row added to its parents'
// with its weight. The Darcy flow (c = 1), the solid (c = dim) and the Biot
// coupling's rows use it.
#ifndef hfpd_hanging_node_condensation_h
#define hfpd_hanging_node_condensation_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  class HangingNodeCondensation
  {
  public:
    /// The hanging-node lines of the scalar Q1 @p dofs, for @p components
    /// unknowns per vertex.
    template <int dim>
    HangingNodeCondensation(const DoFHandler<dim> &dofs,
                            const unsigned int     components);

    /// Whether owned vertex @p g (a DoF index of the scalar handler) hangs.
    bool
    hangs(const types::global_dof_index g) const
    {
      return is_hanging[g - first];
    }

    types::global_dof_index
    n_global_hanging() const
    {
      return n_hanging;
    }

    /// x_h = sum_a w_ha x_a on the owned hanging vertices of @p x (owned
    /// entries, not ghosted). Collective.
    void
    interpolate(TrilinosWrappers::MPI::Vector &x) const;

    /// r_a += sum_h w_ha r_h, then r_h = 0: the rows of P^T r. Collective.
    void
    condense(TrilinosWrappers::MPI::Vector &r) const;

    /// @p P on the free unknowns: the identity on the rows of the vertices
    /// that do not hang, w_ha on a hanging vertex's rows, where
    /// @p prescribed (a global interleaved index of a parent) says
    /// whether that parent's unknown is prescribed, which takes no share
    /// (its increment is zero).
    void
    prolongation(const std::function<bool(types::global_dof_index)> &prescribed,
                 TrilinosWrappers::SparseMatrix                     &P) const;

    /// @p result = P^T @p M P with prolongation()'s P, plus M's own
    /// diagonal on the hanging rows (whose rows and columns P^T M P leaves
    /// zero, and whose increments are then zero): the system of the
    /// conforming space, as a matrix for a multigrid or a solve. Collective.
    void
    condense_matrix(const TrilinosWrappers::SparseMatrix &prolongation,
                    const TrilinosWrappers::SparseMatrix &M,
                    TrilinosWrappers::SparseMatrix       &result) const;

  private:
    unsigned int            components;
    types::global_dof_index first = 0;
    /// P restricted to the hanging rows: P(c h + k, c a + k) = w_ha.
    TrilinosWrappers::SparseMatrix        weights;
    mutable TrilinosWrappers::MPI::Vector scratch;
    std::vector<bool>                     is_hanging; // per owned vertex
    types::global_dof_index               n_hanging = 0;
  };
} // namespace hfpd

#endif
