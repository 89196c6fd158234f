#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <hfpd/linear_algebra/hanging_node_condensation.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>

#include <EpetraExt_MatrixMatrix.h>
#include <EpetraExt_Transpose_RowMatrix.h>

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

  void
  HangingNodeCondensation::prolongation(
    const std::function<bool(types::global_dof_index)> &prescribed,
    TrilinosWrappers::SparseMatrix                     &P) const
  {
    const auto                       &rows = scratch.locally_owned_elements();
    TrilinosWrappers::SparsityPattern pattern(rows,
                                              rows,
                                              scratch.get_mpi_communicator());
    const auto                        for_each_entry = [&](const auto &entry) {
      for (std::size_t i = 0; i < is_hanging.size(); ++i)
        for (unsigned int k = 0; k < components; ++k)
          {
            const types::global_dof_index row = components * (first + i) + k;
            if (!is_hanging[i])
              entry(row, row, 1.);
            else
              for (auto w = weights.begin(row); w != weights.end(row); ++w)
                if (!prescribed(w->column()))
                  entry(row, w->column(), w->value());
          }
    };
    for_each_entry([&](const auto row, const auto column, double) {
      pattern.add(row, column);
    });
    pattern.compress();
    P.reinit(pattern);
    for_each_entry([&](const auto row, const auto column, const double value) {
      P.set(row, column, value);
    });
    P.compress(VectorOperation::insert);
  }

  void
  HangingNodeCondensation::condense_matrix(
    const TrilinosWrappers::SparseMatrix &P,
    const TrilinosWrappers::SparseMatrix &M,
    TrilinosWrappers::SparseMatrix       &result) const
  {
    // EpetraExt, with P^T formed first: its transposed product (and so
    // deal.II 9.4's Tmmult()) returned a matrix with a corrupt last row on
    // 2 ranks in 3D.
    auto            &p = const_cast<Epetra_CrsMatrix &>(P.trilinos_matrix());
    Epetra_CrsMatrix MP(Copy, M.trilinos_matrix().RowMap(), 0);
    int              ierr = EpetraExt::MatrixMatrix::Multiply(
      M.trilinos_matrix(), false, p, false, MP);
    AssertThrow(ierr == 0, ExcMessage("EpetraExt::Multiply: M P"));
    EpetraExt::RowMatrix_Transpose transposer;
    const auto      &R = dynamic_cast<const Epetra_CrsMatrix &>(transposer(p));
    Epetra_CrsMatrix PtMP(Copy, R.RowMap(), 0);
    ierr = EpetraExt::MatrixMatrix::Multiply(R, false, MP, false, PtMP);
    AssertThrow(ierr == 0, ExcMessage("EpetraExt::Multiply: P^T M P"));
    // The hanging rows of P^T M P are zero, without even a diagonal in
    // the pattern: copy the product into a pattern that has it.
    const auto                       &rows = scratch.locally_owned_elements();
    TrilinosWrappers::SparsityPattern pattern(rows,
                                              rows,
                                              scratch.get_mpi_communicator());
    std::vector<types::global_dof_index> columns;
    const auto                           row_of = [&](const int l) {
      int       n;
      double   *values;
      int      *local;
      const int e = PtMP.ExtractMyRowView(l, n, values, local);
      AssertThrow(e == 0 && n >= 0,
                  ExcMessage("P^T M P: row " + std::to_string(l) + " has " +
                             std::to_string(n) + " entries"));
      columns.resize(n);
      for (int k = 0; k < n; ++k)
        columns[k] = PtMP.GCID(local[k]);
      return std::make_pair(n, values);
    };
    for (int l = 0; l < PtMP.NumMyRows(); ++l)
      {
        row_of(l);
        const types::global_dof_index row = PtMP.GRID(l);
        pattern.add_entries(row, columns.begin(), columns.end());
        pattern.add(row, row);
      }
    pattern.compress();
    result.reinit(pattern);
    for (int l = 0; l < PtMP.NumMyRows(); ++l)
      {
        const auto [n, values]            = row_of(l);
        const types::global_dof_index row = PtMP.GRID(l);
        result.set(row, n, columns.data(), values);
      }
    result.compress(VectorOperation::insert);
    for (std::size_t i = 0; i < is_hanging.size(); ++i)
      if (is_hanging[i])
        for (unsigned int k = 0; k < components; ++k)
          {
            const types::global_dof_index row = components * (first + i) + k;
            result.add(row, row, M.diag_element(row));
          }
    result.compress(VectorOperation::add);
  }

  template HangingNodeCondensation::HangingNodeCondensation(
    const DoFHandler<2> &,
    const unsigned int);
  template HangingNodeCondensation::HangingNodeCondensation(
    const DoFHandler<3> &,
    const unsigned int);
} // namespace hfpd
