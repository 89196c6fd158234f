#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <hfpd/flow/q1_element_matrices.h>

namespace hfpd
{
  namespace
  {
    // The quadrature of all Q1 element matrices: 2^dim Gauss points.
    template <int dim, typename Integrand>
    void
    integrate(const typename DoFHandler<dim>::active_cell_iterator &cell,
              const Integrand                                      &add)
    {
      MappingQ<dim> mapping(1);
      FEValues<dim> fe_values(mapping,
                              cell->get_fe(),
                              QGauss<dim>(2),
                              update_values | update_gradients |
                                update_JxW_values);
      fe_values.reinit(cell);
      for (const unsigned int q : fe_values.quadrature_point_indices())
        add(fe_values, q);
    }
  } // namespace

  template <int dim>
  void
  q1_element_matrices(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    FullMatrix<double>                                   &mass,
    FullMatrix<double>                                   &stiffness)
  {
    const unsigned int n = cell->get_fe().n_dofs_per_cell();
    mass.reinit(n, n);
    stiffness.reinit(n, n);
    integrate<dim>(cell, [&](const FEValues<dim> &fe_values, const unsigned q) {
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            mass(i, j) += fe_values.shape_value(i, q) *
                          fe_values.shape_value(j, q) * fe_values.JxW(q);
            stiffness(i, j) += fe_values.shape_grad(i, q) *
                               fe_values.shape_grad(j, q) * fe_values.JxW(q);
          }
    });
  }

  template <int dim>
  void
  q1_coupling_element_matrix(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    FullMatrix<double>                                   &coupling)
  {
    const unsigned int n = cell->get_fe().n_dofs_per_cell();
    coupling.reinit(n, dim * n);
    integrate<dim>(cell, [&](const FEValues<dim> &fe_values, const unsigned q) {
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          for (unsigned int d = 0; d < dim; ++d)
            coupling(i, dim * j + d) += fe_values.shape_value(i, q) *
                                        fe_values.shape_grad(j, q)[d] *
                                        fe_values.JxW(q);
    });
  }

  template void
  q1_coupling_element_matrix<2>(const DoFHandler<2>::active_cell_iterator &,
                                FullMatrix<double> &);
  template void
  q1_coupling_element_matrix<3>(const DoFHandler<3>::active_cell_iterator &,
                                FullMatrix<double> &);
  template void
  q1_element_matrices<2>(const DoFHandler<2>::active_cell_iterator &,
                         FullMatrix<double> &,
                         FullMatrix<double> &);
  template void
  q1_element_matrices<3>(const DoFHandler<3>::active_cell_iterator &,
                         FullMatrix<double> &,
                         FullMatrix<double> &);
} // namespace hfpd
