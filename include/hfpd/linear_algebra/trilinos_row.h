// hfpd: visit the stored entries of one locally owned row of a Trilinos
// matrix.
//
// Why not deal.II's row iterators (matrix.begin(row) ... matrix.end(row)):
// each begin() and each end() (evaluated once per entry in a for loop)
// copies a row, end() the next non-empty one, into newly allocated
// vectors. On Ex. 1's u-p Jacobian that cost about 30 us a row, 0.2 s of
// the 0.25 s assembly; a view of the Epetra row costs nothing.
#ifndef hfpd_trilinos_row_h
#define hfpd_trilinos_row_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/types.h>
#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

namespace hfpd
{
  /// Call @p visit(column, value) for every stored entry of @p row (global
  /// index, owned by this rank) of @p matrix.
  template <typename Visitor>
  void
  for_each_in_row(const dealii::TrilinosWrappers::SparseMatrix &matrix,
                  const dealii::types::global_dof_index         row,
                  const Visitor                                &visit)
  {
    const Epetra_CrsMatrix &m = matrix.trilinos_matrix();
    const int               local =
      m.LRID(static_cast<dealii::TrilinosWrappers::types::int_type>(row));
    Assert(local >= 0, dealii::ExcMessage("row is not owned by this rank"));
    int     n       = 0;
    double *values  = nullptr;
    int    *indices = nullptr;
    m.ExtractMyRowView(local, n, values, indices);
    for (int k = 0; k < n; ++k)
      visit(static_cast<dealii::types::global_dof_index>(
              dealii::TrilinosWrappers::global_column_index(m, indices[k])),
            values[k]);
  }
} // namespace hfpd

#endif
