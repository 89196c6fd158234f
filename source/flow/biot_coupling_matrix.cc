#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <hfpd/flow/biot_coupling_matrix.h>
#include <hfpd/flow/q1_element_matrices.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>

namespace hfpd
{
  template <int dim>
  BiotCouplingMatrix<dim>::BiotCouplingMatrix(
    const DoFHandler<dim> &pressure_dofs)
    : dofs(pressure_dofs)
  {
    owned_displacement = interleaved_owned(dofs.locally_owned_dofs(), dim);
    if (dofs.get_triangulation().has_hanging_nodes())
      hanging_rows = std::make_unique<HangingNodeCondensation>(dofs, 1);
  }

  template <int dim>
  double
  BiotCouplingMatrix<dim>::biot_coefficient(const ElementProperties &element)
  {
    return element.biot;
  }

  template <int dim>
  void
  BiotCouplingMatrix<dim>::assemble(
    const DamagePermeabilityCoupling<dim> &coupling)
  {
    const auto                          &owned = dofs.locally_owned_dofs();
    const unsigned int                   n = dofs.get_fe().n_dofs_per_cell();
    std::vector<types::global_dof_index> cell_dofs(n), columns(dim * n);
    const auto cells_around_owned_rows = [&](const auto &visit) {
      for (const auto &cell : dofs.active_cell_iterators())
        if (!cell->is_artificial())
          {
            cell->get_dof_indices(cell_dofs);
            for (unsigned int j = 0; j < n; ++j)
              for (unsigned int d = 0; d < dim; ++d)
                columns[dim * j + d] = dim * cell_dofs[j] + d;
            visit(cell);
          }
    };
    if (!has_pattern)
      {
        TrilinosWrappers::SparsityPattern pattern(owned,
                                                  owned_displacement,
                                                  dofs.get_communicator()),
          pattern_q(owned_displacement, owned, dofs.get_communicator());
        cells_around_owned_rows([&](const auto &) {
          for (const auto row : cell_dofs)
            if (owned.is_element(row))
              {
                pattern.add_entries(row, columns.begin(), columns.end());
                for (unsigned int d = 0; d < dim; ++d)
                  pattern_q.add_entries(dim * row + d,
                                        cell_dofs.begin(),
                                        cell_dofs.end());
              }
        });
        pattern.compress();
        pattern_q.compress();
        matrix_qt.reinit(pattern);
        matrix_q.reinit(pattern_q);
        has_pattern = true;
      }
    std::vector<double> alpha(dofs.get_triangulation().n_active_cells(), 0.);
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial())
        alpha[cell->active_cell_index()] =
          biot_coefficient(coupling[cell->active_cell_index()]);
    // Zeroing and compressing the matrices is collective: every rank
    // reassembles when any rank's coefficients changed.
    const bool changed = alpha != assembled_alpha;
    if (Utilities::MPI::max(changed ? 1 : 0, dofs.get_communicator()) == 0)
      return;
    assembled_alpha = alpha;
    if (unit_matrices.empty())
      {
        unit_matrices.resize(alpha.size());
        for (const auto &cell : dofs.active_cell_iterators())
          if (!cell->is_artificial())
            q1_coupling_element_matrix<dim>(
              cell, unit_matrices[cell->active_cell_index()]);
      }
    matrix_qt = 0;
    matrix_q  = 0;
    cells_around_owned_rows([&](const auto &cell) {
      const auto  &unit = unit_matrices[cell->active_cell_index()];
      const double a    = alpha[cell->active_cell_index()];
      for (unsigned int i = 0; i < n; ++i)
        if (owned.is_element(cell_dofs[i]))
          for (unsigned int k = 0; k < dim * n; ++k)
            {
              matrix_qt.add(cell_dofs[i], columns[k], a * unit(i, k));
              // Q's rows of node i hold the entries of its columns in Q^T.
              const unsigned int j = k / dim, d = k % dim;
              matrix_q.add(dim * cell_dofs[i] + d,
                           cell_dofs[j],
                           a * unit(j, dim * i + d));
            }
    });
    matrix_qt.compress(VectorOperation::add);
    matrix_q.compress(VectorOperation::add);
  }

  template <int dim>
  void
  BiotCouplingMatrix<dim>::assemble_from_rows(
    const std::function<void(types::global_dof_index, NodeRows &)> &rows)
  {
    const auto                       &owned = dofs.locally_owned_dofs();
    const auto                        comm  = dofs.get_communicator();
    std::vector<NodeRows>             all(owned.n_elements());
    TrilinosWrappers::SparsityPattern pattern(owned, owned_displacement, comm),
      pattern_q(owned_displacement, owned, comm);
    for (unsigned int k = 0; k < all.size(); ++k)
      {
        const auto g = owned.nth_index_in_set(k);
        rows(g, all[k]);
        pattern.add_entries(g,
                            all[k].u_columns.begin(),
                            all[k].u_columns.end());
        for (unsigned int d = 0; d < dim; ++d)
          pattern_q.add_entries(dim * g + d,
                                all[k].p_columns.begin(),
                                all[k].p_columns.end());
      }
    pattern.compress();
    pattern_q.compress();
    matrix_qt.reinit(pattern);
    matrix_q.reinit(pattern_q);
    for (unsigned int k = 0; k < all.size(); ++k)
      {
        const auto      g = owned.nth_index_in_set(k);
        const NodeRows &r = all[k];
        for (unsigned int c = 0; c < r.u_columns.size(); ++c)
          matrix_qt.add(g, r.u_columns[c], r.qt_values[c]);
        for (unsigned int c = 0; c < r.p_columns.size(); ++c)
          for (unsigned int d = 0; d < dim; ++d)
            matrix_q.add(dim * g + d, r.p_columns[c], r.q_values[dim * c + d]);
      }
    matrix_qt.compress(VectorOperation::add);
    matrix_q.compress(VectorOperation::add);
    has_pattern = true;
  }

  template <int dim>
  void
  BiotCouplingMatrix<dim>::content_jump(
    const TrilinosWrappers::MPI::Vector &u_a,
    TrilinosWrappers::MPI::Vector       &jump)
  {
    if (!has_content())
      {
        content.reinit(dofs.locally_owned_dofs(), dofs.get_communicator());
        volume_change(u_a, content);
        jump = 0;
        return;
      }
    volume_change(u_a, jump);
    jump -= content;
  }

  template <int dim>
  void
  BiotCouplingMatrix<dim>::volume_change(
    const TrilinosWrappers::MPI::Vector &du,
    TrilinosWrappers::MPI::Vector       &change) const
  {
    matrix_qt.vmult(change, du);
    if (hanging_rows)
      hanging_rows->condense(change);
  }

  template class BiotCouplingMatrix<2>;
  template class BiotCouplingMatrix<3>;
} // namespace hfpd
