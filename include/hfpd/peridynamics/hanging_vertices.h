// hfpd: the hanging vertices of a graded mesh in the solid's nodal vectors
// (dim values per local node, in PD-node order): HangingNodeCondensation on
// the interleaved displacement DoFs, copied in and out. The hanging
// vertices lie in the finite element zone only, away from every family.
#ifndef hfpd_hanging_vertices_h
#define hfpd_hanging_vertices_h

#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/linear_algebra/hanging_node_condensation.h>
#include <hfpd/peridynamics/peridynamic_solid.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class HangingVertices
  {
  public:
    /// Throws if a hanging vertex lies within the fine region (where
    /// families need complete neighbours of volume dx^dim).
    explicit HangingVertices(const PeridynamicSolid<dim> &solid);

    /// Per local node (owned and halo): whether it hangs.
    const std::vector<bool> &
    hanging() const
    {
      return is_hanging;
    }

    /// The hanging-node lines on the interleaved displacement DoFs.
    const HangingNodeCondensation &
    condensation_rows() const
    {
      return condensation;
    }

    types::global_dof_index
    n_global_hanging() const
    {
      return condensation.n_global_hanging();
    }

    /// u_h = sum_a w_ha u_a for the owned hanging nodes of @p u (the halo
    /// is left to the caller's exchange). Collective.
    void
    interpolate(std::vector<double> &u) const;

    /// The owned rows of @p r become those of P^T r. Collective.
    void
    condense(std::vector<double> &r) const;

  private:
    /// Copy the owned rows of @p values into values_on_dofs and back.
    void
    copy_in(const std::vector<double> &values) const;
    void
    copy_out(std::vector<double> &values) const;

    HangingNodeCondensation               condensation;
    mutable TrilinosWrappers::MPI::Vector values_on_dofs;
    /// Per owned node, its row dim (g - first) in the local vectors.
    std::vector<std::size_t> row;
    std::vector<bool>        is_hanging;
  };
} // namespace hfpd

#endif
