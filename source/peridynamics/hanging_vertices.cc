#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <hfpd/errors.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/peridynamics/hanging_vertices.h>

#include <sstream>

namespace hfpd
{
  template <int dim>
  HangingVertices<dim>::HangingVertices(const PeridynamicSolid<dim> &solid)
    : solid(solid)
  {
    const auto &node_dofs = solid.node_dof_handler();
    const auto &owned     = node_dofs.locally_owned_dofs();
    const auto  first     = first_owned(owned);
    const auto  comm      = solid.communicator();
    IndexSet    relevant;
    DoFTools::extract_locally_relevant_dofs(node_dofs, relevant);
    AffineConstraints<double> constraints(relevant);
    DoFTools::make_hanging_node_constraints(node_dofs, constraints);
    constraints.close();

    const auto owned_dofs = interleaved_owned(owned, dim);
    TrilinosWrappers::SparsityPattern pattern(owned_dofs, owned_dofs, comm);
    const std::size_t                 n_owned = solid.n_owned_nodes();
    row.resize(n_owned);
    is_hanging.assign(solid.n_local_nodes(), false);
    std::vector<double> flag(solid.n_local_nodes(), 0.);
    for (std::size_t i = 0; i < n_owned; ++i)
      {
        const auto g = solid.global_index[i];
        row[i]       = dim * (g - first);
        if (!constraints.is_constrained(g))
          continue;
        if (solid.scene_of().distance_to_fine_region(solid.position[i]) <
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
        flag[i] = 1;
        for (const auto &entry : *constraints.get_constraint_entries(g))
          for (unsigned int d = 0; d < dim; ++d)
            pattern.add(dim * g + d, dim * entry.first + d);
      }
    pattern.compress();
    weights.reinit(pattern);
    for (std::size_t i = 0; i < n_owned; ++i)
      if (flag[i] > 0)
        {
          const auto g = solid.global_index[i];
          for (const auto &entry : *constraints.get_constraint_entries(g))
            for (unsigned int d = 0; d < dim; ++d)
              weights.set(dim * g + d, dim * entry.first + d, entry.second);
        }
    weights.compress(VectorOperation::insert);
    free_values.reinit(owned_dofs, comm);
    hanging_values.reinit(owned_dofs, comm);

    n_hanging = Utilities::MPI::sum<types::global_dof_index>(
      std::count(flag.begin(), flag.begin() + n_owned, 1.), comm);
    solid.halo_exchange().update(flag, 1);
    for (std::size_t i = 0; i < flag.size(); ++i)
      is_hanging[i] = flag[i] > 0;
  }

  template <int dim>
  void
  HangingVertices<dim>::interpolate(std::vector<double> &u) const
  {
    double *x = free_values.trilinos_vector()[0];
    for (std::size_t i = 0; i < row.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        x[row[i] + d] = is_hanging[i] ? 0. : u[dim * i + d];
    weights.vmult(hanging_values, free_values);
    const double *y = hanging_values.trilinos_vector()[0];
    for (std::size_t i = 0; i < row.size(); ++i)
      if (is_hanging[i])
        for (unsigned int d = 0; d < dim; ++d)
          u[dim * i + d] = y[row[i] + d];
  }

  template <int dim>
  void
  HangingVertices<dim>::condense(std::vector<double> &r) const
  {
    double *y = hanging_values.trilinos_vector()[0];
    for (std::size_t i = 0; i < row.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        y[row[i] + d] = is_hanging[i] ? r[dim * i + d] : 0.;
    weights.Tvmult(free_values, hanging_values);
    const double *x = free_values.trilinos_vector()[0];
    for (std::size_t i = 0; i < row.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        r[dim * i + d] = is_hanging[i] ? 0. : r[dim * i + d] + x[row[i] + d];
  }

  template class HangingVertices<2>;
  template class HangingVertices<3>;
} // namespace hfpd
