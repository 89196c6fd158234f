#include <hfpd/scene_fields.h>

namespace hfpd
{
  template <int dim>
  TrilinosWrappers::MPI::Vector
  SceneFields<dim>::node_field(
    const std::function<double(std::size_t)> &value_of) const
  {
    TrilinosWrappers::MPI::Vector owned(flow.dof_handler().locally_owned_dofs(),
                                        comm);
    for (std::size_t i = 0; i < solid->n_owned_nodes(); ++i)
      owned[solid->global_index[i]] = value_of(i);
    owned.compress(VectorOperation::insert);
    TrilinosWrappers::MPI::Vector ghosted(
      flow.dof_handler().locally_owned_dofs(),
      flow.locally_relevant_dofs(),
      comm);
    ghosted = owned;
    return ghosted;
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector
  SceneFields<dim>::displacement_component(const unsigned int d) const
  {
    const auto &u = quasi_static->displacement();
    return node_field([&](const std::size_t i) { return u[dim * i + d]; });
  }

  template <int dim>
  TrilinosWrappers::MPI::Vector
  SceneFields<dim>::peridynamic_nodes() const
  {
    return node_field(
      [&](const std::size_t i) { return double(solid->peridynamic[i]); });
  }

  template struct SceneFields<2>;
  template struct SceneFields<3>;
} // namespace hfpd
