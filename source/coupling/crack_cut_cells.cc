#include <hfpd/coupling/crack_cut_cells.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace hfpd
{
  namespace
  {
    /// The bit of the lattice offset @p d, d_c in {-1, 0, 1}.
    template <int dim>
    unsigned int
    neighbour_bit(const std::array<int, dim> &d)
    {
      unsigned int bit = 0, scale = 1;
      for (unsigned int c = 0; c < dim; ++c, scale *= 3)
        bit += (d[c] + 1) * scale;
      return bit;
    }
  } // namespace

  template <int dim>
  void
  compute_broken_neighbour_masks(const PeridynamicSolid<dim>   &solid,
                                 const double                   dx,
                                 TrilinosWrappers::MPI::Vector &node_masks)
  {
    const BondFamilies &bonds = solid.families();
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        std::uint32_t mask = 0;
        for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
          if (bonds.broken[k])
            {
              const Point<dim>    &xj = solid.position[bonds.neighbour[k]];
              std::array<int, dim> d;
              bool                 neighbour = true;
              for (unsigned int c = 0; c < dim; ++c)
                {
                  const double s = (xj[c] - solid.position[i][c]) / dx;
                  d[c]           = static_cast<int>(std::lround(s));
                  neighbour      = neighbour && std::abs(d[c]) <= 1 &&
                              std::abs(s - d[c]) < 0.01;
                }
              if (neighbour)
                mask |= std::uint32_t(1) << neighbour_bit<dim>(d);
            }
        node_masks[solid.global_index[i]] = mask;
      }
  }

  template <int dim>
  bool
  cell_is_cut(const std::vector<double> &vertex_masks)
  {
    const unsigned int n = vertex_masks.size();
    for (unsigned int k = 0; k < n; ++k)
      {
        const auto mask = static_cast<std::uint32_t>(vertex_masks[k]);
        if (mask == 0)
          continue;
        for (unsigned int l = 0; l < n; ++l)
          if (l != k)
            {
              std::array<int, dim> d;
              for (unsigned int c = 0; c < dim; ++c)
                d[c] = int((l >> c) & 1) - int((k >> c) & 1);
              if (mask & (std::uint32_t(1) << neighbour_bit<dim>(d)))
                return true;
            }
      }
    return false;
  }

  template void
  compute_broken_neighbour_masks<2>(const PeridynamicSolid<2> &,
                                    const double,
                                    TrilinosWrappers::MPI::Vector &);
  template void
  compute_broken_neighbour_masks<3>(const PeridynamicSolid<3> &,
                                    const double,
                                    TrilinosWrappers::MPI::Vector &);
  template bool
  cell_is_cut<2>(const std::vector<double> &);
  template bool
  cell_is_cut<3>(const std::vector<double> &);
} // namespace hfpd
