#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/peridynamics/osb_tangent_operator.h>

namespace hfpd
{
  template <int dim>
  OsbTangentOperator<dim>::OsbTangentOperator(
    const QuasiStaticSolver<dim> &problem)
    : problem(problem)
  {
    const auto &solid = problem.peridynamic_solid();
    const auto &owned = solid.node_dof_handler().locally_owned_dofs();
    const auto  first = first_owned(owned);
    row.resize(solid.n_owned_nodes());
    for (std::size_t i = 0; i < row.size(); ++i)
      row[i] = dim * (solid.global_index[i] - first);
  }

  template <int dim>
  void
  OsbTangentOperator<dim>::set_frozen_diagonal(
    const TrilinosWrappers::MPI::Vector &diagonal)
  {
    frozen_diagonal = diagonal;
  }

  template <int dim>
  void
  OsbTangentOperator<dim>::vmult(TrilinosWrappers::MPI::Vector       &dst,
                                 const TrilinosWrappers::MPI::Vector &src) const
  {
    const auto       &solid   = problem.peridynamic_solid();
    const auto       &frozen  = problem.frozen();
    const auto       &columns = problem.frozen_columns();
    const std::size_t n_owned = solid.n_owned_nodes();
    const double     *in      = src.trilinos_vector()[0];
    v.assign(dim * solid.n_local_nodes(), 0.);
    // Zero columns at the frozen components; a hanging vertex's value then
    // comes from its parents (K P v, P the hanging-node interpolation).
    for (std::size_t i = 0; i < n_owned; ++i)
      for (unsigned int d = 0; d < dim; ++d)
        v[dim * i + d] = columns[dim * i + d] ? 0. : in[row[i] + d];
    problem.set_owned(v);
    const auto &forces = problem.force_state();
    forces.dilatation(v, theta);
    forces.internal_force(v, theta, force);
    problem.condense(force); // P^T K P v
    double       *out      = dst.trilinos_vector()[0];
    const double *diagonal = frozen_diagonal.trilinos_vector()[0];
    for (std::size_t i = 0; i < n_owned; ++i)
      for (unsigned int d = 0; d < dim; ++d)
        {
          const std::size_t l = row[i] + d;
          out[l] =
            frozen[dim * i + d] ? diagonal[l] * in[l] : -force[dim * i + d];
        }
  }

  template class OsbTangentOperator<2>;
  template class OsbTangentOperator<3>;
} // namespace hfpd
