#include <deal.II/base/parallel.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <hfpd/peridynamics/finite_element_rows.h>
#include <hfpd/peridynamics/tangent_row_blocks.h>

#include <algorithm>
#include <unordered_map>

namespace hfpd
{
  template <int dim>
  FiniteElementRows<dim>::FiniteElementRows(const PeridynamicSolid<dim> &solid,
                                            const double                 E,
                                            const double                 nu)
  {
    const double      mu      = E / (2 * (1 + nu));
    const double      lambda  = E * nu / ((1 + nu) * (1 - 2 * nu));
    const std::size_t n_owned = solid.n_owned_nodes();
    std::unordered_map<types::global_dof_index, std::int32_t> local_of;
    for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
      local_of.emplace(solid.global_index[k], static_cast<std::int32_t>(k));

    const FE_Q<dim>   fe(1);
    const QGauss<dim> quadrature(2); // exact for the rectangles' integrands
    FEValues<dim>     values(fe,
                         quadrature,
                         update_values | update_gradients | update_JxW_values);
    const auto        element_matrices = [&](const auto &cell) {
      ElementMatrices        m;
      constexpr unsigned int n = n_vertices;
      m.stiffness.assign(dim * n * dim * n, 0.);
      m.pore.assign(dim * n * n, 0.);
      values.reinit(cell);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        for (unsigned int a = 0; a < n; ++a)
          for (unsigned int b = 0; b < n; ++b)
            {
              const auto  &ga = values.shape_grad(a, q);
              const auto  &gb = values.shape_grad(b, q);
              const double w  = values.JxW(q);
              for (unsigned int r = 0; r < dim; ++r)
                {
                  m.pore[(dim * a + r) * n + b] +=
                    w * ga[r] * values.shape_value(b, q);
                  for (unsigned int s = 0; s < dim; ++s)
                    m.stiffness[(dim * a + r) * dim * n + dim * b + s] +=
                      w * (lambda * ga[r] * gb[s] + mu * ga[s] * gb[r] +
                           (r == s ? mu * (ga * gb) : 0.));
                }
            }
      return m;
    };

    // The cells around each owned finite element vertex, ghost cells too:
    // their vertices lie within sqrt(dim) dx of it, inside the halo.
    row_of_node.assign(n_owned, no_row);
    std::vector<std::vector<std::pair<std::int32_t, unsigned int>>> around;
    std::vector<types::global_dof_index> dofs(n_vertices);
    for (const auto &cell : solid.node_dof_handler().active_cell_iterators())
      {
        if (cell->is_artificial())
          continue;
        cell->get_dof_indices(dofs);
        Cell c;
        bool needed = false;
        for (unsigned int a = 0; a < n_vertices; ++a)
          {
            const auto found = local_of.find(dofs[a]);
            c.node[a]        = found == local_of.end() ? no_row : found->second;
            needed           = needed || (c.node[a] != no_row &&
                                static_cast<std::size_t>(c.node[a]) < n_owned &&
                                !solid.peridynamic[c.node[a]]);
          }
        if (!needed)
          continue;
        for (unsigned int a = 0; a < n_vertices; ++a)
          AssertThrow(c.node[a] != no_row,
                      ExcMessage("a cell around a finite element vertex has "
                                 "a vertex outside the PD halo"));
        auto matrices = matrices_of_level.find(cell->level());
        if (matrices == matrices_of_level.end())
          matrices =
            matrices_of_level.emplace(cell->level(), element_matrices(cell))
              .first;
        c.matrices       = &matrices->second;
        const auto index = static_cast<std::int32_t>(cells.size());
        cells.push_back(c);
        for (unsigned int a = 0; a < n_vertices; ++a)
          {
            const auto i = c.node[a];
            if (static_cast<std::size_t>(i) >= n_owned || solid.peridynamic[i])
              continue;
            if (row_of_node[i] == no_row)
              {
                row_of_node[i] = static_cast<std::int32_t>(around.size());
                around.emplace_back();
              }
            around[row_of_node[i]].emplace_back(index, a);
          }
      }
    offsets.assign(1, 0);
    for (const auto &list : around)
      {
        entries.insert(entries.end(), list.begin(), list.end());
        offsets.push_back(entries.size());
      }
  }

  template <int dim>
  void
  FiniteElementRows<dim>::set_internal_force(const std::vector<double> &u,
                                             std::vector<double> &force) const
  {
    constexpr unsigned int n = dim * n_vertices;
    parallel::apply_to_subranges(
      0,
      row_of_node.size(),
      [&](const std::size_t begin, const std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
          {
            if (row_of_node[i] == no_row)
              continue;
            double f[dim] = {};
            for_each_cell(i, [&](const Cell &c, const unsigned int a) {
              for (unsigned int r = 0; r < dim; ++r)
                {
                  const double *K =
                    c.matrices->stiffness.data() + (dim * a + r) * n;
                  for (unsigned int b = 0; b < n_vertices; ++b)
                    for (unsigned int s = 0; s < dim; ++s)
                      f[r] -= K[dim * b + s] * u[dim * c.node[b] + s];
                }
            });
            for (unsigned int r = 0; r < dim; ++r)
              force[dim * i + r] = f[r];
          }
      },
      2000);
  }

  template <int dim>
  void
  FiniteElementRows<dim>::add_pore_pressure_force(
    const std::vector<double> &p,
    const double               alpha,
    std::vector<double>       &force) const
  {
    if (alpha == 0)
      return;
    for (std::size_t i = 0; i < row_of_node.size(); ++i)
      if (row_of_node[i] != no_row)
        for_each_cell(i, [&](const Cell &c, const unsigned int a) {
          for (unsigned int r = 0; r < dim; ++r)
            for (unsigned int b = 0; b < n_vertices; ++b)
              force[dim * i + r] +=
                alpha * c.matrices->pore[(dim * a + r) * n_vertices + b] *
                p[c.node[b]];
        });
  }

  template <int dim>
  void
  FiniteElementRows<dim>::tangent_row(const std::size_t          i,
                                      std::vector<std::int32_t> &columns,
                                      std::vector<double>       &blocks,
                                      std::vector<std::int32_t> &slot) const
  {
    constexpr unsigned int n = dim * n_vertices;
    TangentRowBlocks<dim>  block(columns, blocks, slot);
    block(i); // the diagonal block first, as the OSB rows have it
    for_each_cell(i, [&](const Cell &c, const unsigned int a) {
      for (unsigned int b = 0; b < n_vertices; ++b)
        {
          double *B = block(c.node[b]);
          for (unsigned int r = 0; r < dim; ++r)
            for (unsigned int s = 0; s < dim; ++s)
              B[r * dim + s] +=
                c.matrices->stiffness[(dim * a + r) * n + dim * b + s];
        }
    });
  }

  template <int dim>
  void
  FiniteElementRows<dim>::pore_pressure_row(const std::size_t          i,
                                            const double               alpha,
                                            std::vector<std::int32_t> &columns,
                                            std::vector<double> &values) const
  {
    columns.clear();
    values.clear();
    // At most 3^dim columns: a search is as quick as a slot array.
    const auto column = [&](const std::int32_t k) -> double * {
      const auto at = std::find(columns.begin(), columns.end(), k);
      if (at != columns.end())
        return values.data() + dim * (at - columns.begin());
      columns.push_back(k);
      values.resize(values.size() + dim, 0.);
      return values.data() + values.size() - dim;
    };
    column(i);
    for_each_cell(i, [&](const Cell &c, const unsigned int a) {
      for (unsigned int b = 0; b < n_vertices; ++b)
        {
          double *v = column(c.node[b]);
          for (unsigned int r = 0; r < dim; ++r)
            v[r] += alpha * c.matrices->pore[(dim * a + r) * n_vertices + b];
        }
    });
  }

  template class FiniteElementRows<2>;
  template class FiniteElementRows<3>;
} // namespace hfpd
