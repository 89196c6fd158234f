// hfpd: one row of the solid's tangent while it is built: the local column
// nodes in the order they are first touched (the row's own node first) and
// their dim x dim blocks, found through a per-thread slot array.
#ifndef hfpd_tangent_row_blocks_h
#define hfpd_tangent_row_blocks_h

#include <cstdint>
#include <vector>

namespace hfpd
{
  template <int dim>
  class TangentRowBlocks
  {
  public:
    /// Clears @p columns and @p blocks; @p slot holds -1 for every local
    /// node and does so again when the builder goes.
    TangentRowBlocks(std::vector<std::int32_t> &columns,
                     std::vector<double>       &blocks,
                     std::vector<std::int32_t> &slot)
      : columns(columns)
      , blocks(blocks)
      , slot(slot)
    {
      columns.clear();
      blocks.clear();
    }

    ~TangentRowBlocks()
    {
      for (const auto k : columns)
        slot[k] = -1;
    }

    TangentRowBlocks(const TangentRowBlocks &) = delete;
    TangentRowBlocks &
    operator=(const TangentRowBlocks &) = delete;

    /// The block of column node @p k (row-major), zero when new. Valid
    /// until the next new column.
    double *
    operator()(const std::int32_t k)
    {
      if (slot[k] < 0)
        {
          slot[k] = columns.size();
          columns.push_back(k);
          blocks.resize(blocks.size() + dim * dim, 0.);
        }
      return blocks.data() + dim * dim * slot[k];
    }

  private:
    std::vector<std::int32_t> &columns;
    std::vector<double>       &blocks;
    std::vector<std::int32_t> &slot;
  };
} // namespace hfpd

#endif
