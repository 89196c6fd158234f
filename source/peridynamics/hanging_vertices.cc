#include <hfpd/errors.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/peridynamics/hanging_vertices.h>

#include <sstream>

namespace hfpd
{
  template <int dim>
  HangingVertices<dim>::HangingVertices(const PeridynamicSolid<dim> &solid)
    : condensation(solid.node_dof_handler(), dim)
  {
    const auto &owned = solid.node_dof_handler().locally_owned_dofs();
    const auto  first = first_owned(owned);
    values_on_dofs.reinit(interleaved_owned(owned, dim), solid.communicator());
    row.resize(solid.n_owned_nodes());
    std::vector<double> flag(solid.n_local_nodes(), 0.);
    for (std::size_t i = 0; i < row.size(); ++i)
      {
        const auto g = solid.global_index[i];
        row[i]       = dim * (g - first);
        if (!condensation.hangs(g))
          continue;
        flag[i]       = 1;
        const auto &x = solid.position[i];
        if (solid.scene_of().gap_to_fine_region(x, x) <
            1e-8 * solid.scene_of().dx)
          {
            std::ostringstream message;
            message << "the graded mesh has a hanging vertex inside the fine "
                       "region (the PD zone and 2 delta around it) at ("
                    << solid.position[i]
                    << "): check 'Geometry/Far-field coarsening levels' "
                       "and 'Peridynamics/PD zone'.";
            throw InputError(message.str());
          }
      }
    solid.halo_exchange().update(flag, 1);
    is_hanging.resize(flag.size());
    for (std::size_t i = 0; i < flag.size(); ++i)
      is_hanging[i] = flag[i] > 0;
  }

  template <int dim>
  void
  HangingVertices<dim>::copy_in(const std::vector<double> &values) const
  {
    double *x = values_on_dofs.trilinos_vector()[0];
    for (std::size_t i = 0; i < row.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        x[row[i] + d] = values[dim * i + d];
  }

  template <int dim>
  void
  HangingVertices<dim>::copy_out(std::vector<double> &values) const
  {
    const double *x = values_on_dofs.trilinos_vector()[0];
    for (std::size_t i = 0; i < row.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        values[dim * i + d] = x[row[i] + d];
  }

  template <int dim>
  void
  HangingVertices<dim>::interpolate(std::vector<double> &u) const
  {
    copy_in(u);
    condensation.interpolate(values_on_dofs);
    copy_out(u);
  }

  template <int dim>
  void
  HangingVertices<dim>::condense(std::vector<double> &r) const
  {
    copy_in(r);
    condensation.condense(values_on_dofs);
    copy_out(r);
  }

  template class HangingVertices<2>;
  template class HangingVertices<3>;
} // namespace hfpd
