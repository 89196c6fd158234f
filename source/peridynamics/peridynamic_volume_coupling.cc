#include <hfpd/errors.h>
#include <hfpd/peridynamics/peridynamic_volume_coupling.h>

#include <utility>

namespace hfpd
{
  template <int dim>
  PeridynamicVolumeCoupling<dim>::PeridynamicVolumeCoupling(
    const PeridynamicSolid<dim> &solid)
    : solid(solid)
  {
    const auto &bonds = solid.families();
    const auto &x     = solid.position;
    inverse_shape.resize(solid.n_family_nodes());
    for (std::size_t i = 0; i < inverse_shape.size(); ++i)
      {
        Tensor<2, dim> K;
        for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
          {
            const Tensor<1, dim> xi = x[bonds.neighbour[k]] - x[i];
            K += bonds.weighted_volume[k] * outer_product(xi, xi);
          }
        // A family within one line (or plane) has no inverse: m >= 1 puts
        // the nearest neighbours of every direction in it.
        if (!(std::abs(determinant(K)) > 0))
          throw NumericalError("the PD family of node " +
                               std::to_string(solid.global_index[i]) +
                               " spans fewer than 'Dimension' directions; "
                               "its shape tensor has no inverse.");
        inverse_shape[i] = invert(K);
      }
  }

  template <int dim>
  template <typename Pair>
  void
  PeridynamicVolumeCoupling<dim>::fill_row(const std::size_t          i,
                                           const double               scale,
                                           std::vector<std::int32_t> &columns,
                                           std::vector<double>       &values,
                                           const Pair &pair) const
  {
    const auto &bonds = solid.families();
    const auto &x     = solid.position;
    const auto  n     = bonds.offsets[i + 1] - bonds.offsets[i];
    columns.assign(1 + n, static_cast<std::int32_t>(i));
    values.assign(dim * (1 + n), 0.);
    for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
      {
        const std::size_t j     = bonds.neighbour[k];
        const auto        col   = 1 + (k - bonds.offsets[i]);
        columns[col]            = static_cast<std::int32_t>(j);
        const auto [on_i, on_j] = pair(j, x[j] - x[i]);
        const double w_V        = scale * bonds.weighted_volume[k];
        for (unsigned int e = 0; e < dim; ++e)
          {
            values[e] += w_V * on_i[e];
            values[dim * col + e] += w_V * on_j[e];
          }
      }
  }

  template <int dim>
  void
  PeridynamicVolumeCoupling<dim>::volume_row(const std::size_t          i,
                                             const double               alpha,
                                             std::vector<std::int32_t> &columns,
                                             std::vector<double> &values) const
  {
    fill_row(i,
             alpha * solid.volume[i],
             columns,
             values,
             [&](const std::size_t, const Tensor<1, dim> &xi) {
               const Tensor<1, dim> g = inverse_shape[i] * xi;
               return std::make_pair(-g, g);
             });
  }

  // Bond k of i couples i's row to p_i through K_i^{-1} and to p_j through
  // K_j^{-1} (the transpose of j's volume row, whose bond to i has the same
  // w V_i V_j: the partial volumes are symmetric).
  template <int dim>
  void
  PeridynamicVolumeCoupling<dim>::force_row(const std::size_t          i,
                                            const double               alpha,
                                            std::vector<std::int32_t> &columns,
                                            std::vector<double> &values) const
  {
    fill_row(i,
             -alpha * solid.volume[i],
             columns,
             values,
             [&](const std::size_t j, const Tensor<1, dim> &xi) {
               return std::make_pair(Tensor<1, dim>(inverse_shape[i] * xi),
                                     Tensor<1, dim>(inverse_shape[j] * xi));
             });
  }

  template class PeridynamicVolumeCoupling<2>;
  template class PeridynamicVolumeCoupling<3>;
} // namespace hfpd
