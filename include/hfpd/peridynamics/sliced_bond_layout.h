// hfpd: the bond families in sliced ELLPACK form (SELL-C-sigma with sigma =
// C), the layout of the vectorised force loops.
#ifndef hfpd_sliced_bond_layout_h
#define hfpd_sliced_bond_layout_h

#include <hfpd/peridynamics/bond_families.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hfpd
{
  /// The families of BondFamilies cut into chunks of `width` consecutive
  /// nodes; a chunk stores its nodes' bonds column by column: slot
  /// offset[c] + t width + l holds bond t of lane l's node, in the order of
  /// the node's CSR family. A loop over the lanes of one column is then a
  /// vector operation with unit-stride loads of the per-bond data, and each
  /// lane sums its node's bonds in the CSR order: the sums are the scalar
  /// loop's, bit for bit, whatever the vector width. A chunk is as long as
  /// its longest family; the shorter ones are padded with slots that point
  /// at the lane's own node and carry zero coefficients (xi = 0, no
  /// contribution). Owned nodes and halo nodes with families are chunked
  /// apart, so that the force loop (owned nodes) runs over the first
  /// n_owned_chunks() chunks.
  class SlicedBondLayout
  {
  public:
    /// Lanes per chunk: a multiple of every vector width in use (2, 4, 8
    /// doubles), fixed so that the layout does not depend on the build.
    static constexpr unsigned int width = 8;

    /// The layout of @p bonds, whose first @p n_owned nodes are the owned
    /// ones.
    void
    reinit(const BondFamilies &bonds, const std::size_t n_owned);

    std::size_t
    n_chunks() const
    {
      return first_node.size() - 1;
    }

    std::size_t
    n_owned_chunks() const
    {
      return owned_chunks;
    }

    /// Slots per lane in chunk @p c.
    std::size_t
    length(const std::size_t c) const
    {
      return (offset[c + 1] - offset[c]) / width;
    }

    /// The nodes of chunk c are [first_node[c], first_node[c + 1]); lanes
    /// past the last node (at the end of the owned or the halo part) point
    /// at the chunk's first node and carry only padding.
    std::vector<std::uint32_t> first_node;
    std::vector<std::uint64_t> offset; // n_chunks() + 1, in slots
    std::vector<std::int32_t>  neighbour;

    /// The slot of bond k of node i (k counted from the family's start).
    std::size_t
    slot(const std::size_t i, const std::size_t k) const
    {
      const std::size_t c = chunk_of(i);
      return offset[c] + k * width + (i - first_node[c]);
    }

    /// Per-bond values (CSR order) in slot order, zero on the padding.
    std::vector<double>
    sliced(const BondFamilies &bonds, const std::vector<double> &values) const;

    /// Slots over bonds: the padding's share of the layout (1 = none).
    double
    padding_ratio() const
    {
      return n_bonds == 0 ? 1. : double(neighbour.size()) / n_bonds;
    }

  private:
    std::size_t
    chunk_of(const std::size_t i) const
    {
      return i < n_owned ? i / width : owned_chunks + (i - n_owned) / width;
    }

    std::size_t n_owned = 0, owned_chunks = 0, n_bonds = 0;
  };
} // namespace hfpd

#endif
