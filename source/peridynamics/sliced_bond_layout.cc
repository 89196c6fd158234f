#include <hfpd/peridynamics/sliced_bond_layout.h>

#include <algorithm>

namespace hfpd
{
  void
  SlicedBondLayout::reinit(const BondFamilies &bonds, const std::size_t owned)
  {
    n_owned             = owned;
    n_bonds             = bonds.n_bonds();
    const std::size_t n = bonds.n_nodes();
    const auto cuts     = [&](const std::size_t begin, const std::size_t end) {
      for (std::size_t i = begin; i < end; i += width)
        first_node.push_back(i);
    };
    first_node.clear();
    cuts(0, n_owned);
    owned_chunks = first_node.size();
    cuts(n_owned, n);
    first_node.push_back(n);

    offset.assign(1, 0);
    for (std::size_t c = 0; c + 1 < first_node.size(); ++c)
      {
        unsigned int longest = 0;
        for (std::size_t i = first_node[c]; i < first_node[c + 1]; ++i)
          longest = std::max(longest, bonds.family_size(i));
        offset.push_back(offset.back() + std::size_t(longest) * width);
      }
    // Padding points at the lane's own node (the chunk's first one for the
    // lanes past its end).
    neighbour.resize(offset.back());
    for (std::size_t c = 0; c + 1 < offset.size(); ++c)
      for (std::size_t t = 0; t < length(c); ++t)
        for (unsigned int l = 0; l < width; ++l)
          {
            const std::size_t i           = first_node[c] + l;
            const bool        lane_in_use = i < first_node[c + 1];
            neighbour[offset[c] + t * width + l] =
              lane_in_use && t < bonds.family_size(i) ?
                bonds.neighbour[bonds.offsets[i] + t] :
                static_cast<std::int32_t>(lane_in_use ? i : first_node[c]);
          }
  }

  std::vector<double>
  SlicedBondLayout::sliced(const BondFamilies        &bonds,
                           const std::vector<double> &values) const
  {
    std::vector<double> out(neighbour.size(), 0.);
    for (std::size_t i = 0; i < bonds.n_nodes(); ++i)
      for (std::size_t k = 0; k < bonds.family_size(i); ++k)
        out[slot(i, k)] = values[bonds.offsets[i] + k];
    return out;
  }
} // namespace hfpd
