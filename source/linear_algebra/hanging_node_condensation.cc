#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <hfpd/linear_algebra/hanging_node_condensation.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>

namespace hfpd
{
  template <int dim>
  HangingNodeCondensation::HangingNodeCondensation(
    const DoFHandler<dim> &dofs,
    const unsigned int     components)
    : components(components)
  {
    const auto &owned = dofs.locally_owned_dofs();
    const auto  comm  = dofs.get_communicator();
    first             = first_owned(owned);
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    AffineConstraints<double> constraints(relevant);
    DoFTools::make_hanging_node_constraints(dofs, constraints);
    constraints.close();

    const auto owned_rows = interleaved_owned(owned, components);
    TrilinosWrappers::SparsityPattern pattern(owned_rows, owned_rows, comm);
    is_hanging.assign(owned.n_elements(), false);
    for (const auto g : owned)
      if (constraints.is_constrained(g))
        {
          is_hanging[g - first] = true;
          for (const auto &[a, w] : *constraints.get_constraint_entries(g))
            for (unsigned int k = 0; k < components; ++k)
              pattern.add(components * g + k, components * a + k);
        }
    pattern.compress();
    weights.reinit(pattern);
    for (const auto g : owned)
      if (is_hanging[g - first])
        for (const auto &[a, w] : *constraints.get_constraint_entries(g))
          for (unsigned int k = 0; k < components; ++k)
            weights.set(components * g + k, components * a + k, w);
    weights.compress(VectorOperation::insert);
    scratch.reinit(owned_rows, comm);
    n_hanging = Utilities::MPI::sum<types::global_dof_index>(
      std::count(is_hanging.begin(), is_hanging.end(), true), comm);
  }

  void
  HangingNodeCondensation::interpolate(TrilinosWrappers::MPI::Vector &x) const
  {
    // The parents never hang (deal.II's closed lines resolve chains).
    weights.vmult(scratch, x);
    double       *v = x.trilinos_vector()[0];
    const double *y = scratch.trilinos_vector()[0];
    for (std::size_t i = 0; i < is_hanging.size(); ++i)
      if (is_hanging[i])
        for (unsigned int k = 0; k < components; ++k)
          v[components * i + k] = y[components * i + k];
  }

  void
  HangingNodeCondensation::condense(TrilinosWrappers::MPI::Vector &r) const
  {
    double *v = r.trilinos_vector()[0];
    double *y = scratch.trilinos_vector()[0];
    for (std::size_t i = 0; i < is_hanging.size(); ++i)
      for (unsigned int k = 0; k < components; ++k)
        {
          const std::size_t l = components * i + k;
          y[l]                = is_hanging[i] ? v[l] : 0.;
          v[l]                = is_hanging[i] ? 0. : v[l];
        }
    // r += P_h^T y: Tvmult_add gathers the parents' shares across ranks.
    weights.Tvmult_add(r, scratch);
  }

  template HangingNodeCondensation::HangingNodeCondensation(
    const DoFHandler<2> &,
    const unsigned int);
  template HangingNodeCondensation::HangingNodeCondensation(
    const DoFHandler<3> &,
    const unsigned int);
} // namespace hfpd
