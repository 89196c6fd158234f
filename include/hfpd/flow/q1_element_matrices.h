// hfpd: the Q1 element matrices of one cell.
#ifndef hfpd_q1_element_matrices_h
#define hfpd_q1_element_matrices_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/full_matrix.h>

namespace hfpd
{
  using namespace dealii;

  /// The unit-coefficient Q1 matrices of @p cell with 2^dim Gauss points per
  /// direction pair (the paper's four points in 2D): mass M_ij = int N_i N_j
  /// (S = s M, Eq. 3.1.4) and stiffness K_ij = int grad N_i . grad N_j
  /// (H = k/mu_w K, Eq. 3.1.3). On hfpd's uniform meshes every cell is a
  /// translate of every other, so these are computed once and scaled by the
  /// element's coefficients in the assembly loop.
  template <int dim>
  void
  q1_element_matrices(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    FullMatrix<double>                                   &mass,
    FullMatrix<double>                                   &stiffness);

  /// The unit-coefficient Q1 coupling matrix of @p cell (the transpose of
  /// the paper's Q of Eq. 3.1.2 with alpha = 1, m the identity in Voigt
  /// form, N_u = N_p): C(i, dim j + d) = int N_i dN_j/dx_d, so that
  /// sum_j C(i, dim j + d) u_{j,d} = int N_i div u. Rows are pressure DoFs,
  /// columns the displacement DoFs of the cell's vertices, components
  /// interleaved. Same quadrature as q1_element_matrices().
  template <int dim>
  void
  q1_coupling_element_matrix(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    FullMatrix<double>                                   &coupling);
} // namespace hfpd

#endif
