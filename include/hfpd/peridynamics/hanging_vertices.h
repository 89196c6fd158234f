// hfpd: the hanging vertices of a graded mesh in the solid's nodal vectors.
// A hanging vertex lies on the face of a coarser cell; its displacement is
// the interpolation of the face's vertices (its parents), u_h = sum w u_a,
// and its equation is the parents': the conforming Q1 space is u = P u_free
// and the equations are P^T r = 0 (deal.II's AffineConstraints' hanging-node
// lines, applied to the solid's vectors of PD-node order). The hanging
// vertices lie in the finite element zone only, away from every family.
#ifndef hfpd_hanging_vertices_h
#define hfpd_hanging_vertices_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class HangingVertices
  {
  public:
    /// The hanging-node constraints of the solid's node DoFHandler; throws
    /// if a hanging vertex lies within the fine region (where families
    /// need complete neighbours of volume dx^dim).
    explicit HangingVertices(const PeridynamicSolid<dim> &solid);

    /// Per local node (owned and halo): whether it hangs.
    const std::vector<bool> &
    hanging() const
    {
      return is_hanging;
    }

    types::global_dof_index
    n_global_hanging() const
    {
      return n_hanging;
    }

    /// u_h = sum_a w_ha u_a for the owned hanging nodes of @p u (dim values
    /// per local node; the halo is left to the caller's exchange). Collective.
    void
    interpolate(std::vector<double> &u) const;

    /// r_a += sum_h w_ha r_h over the owned rows of @p r (dim values per
    /// local node), then r_h = 0: the rows of P^T r. Collective.
    void
    condense(std::vector<double> &r) const;

  private:
    const PeridynamicSolid<dim> &solid;
    /// P restricted to the hanging rows: P(dim h + d, dim a + d) = w_ha,
    /// on the interleaved displacement DoFs.
    TrilinosWrappers::SparseMatrix weights;
    mutable TrilinosWrappers::MPI::Vector free_values, hanging_values;
    /// Per owned node, its row dim (g - first) in the local vectors.
    std::vector<std::size_t> row;
    std::vector<bool>        is_hanging;
    types::global_dof_index  n_hanging = 0;
  };
} // namespace hfpd

#endif
