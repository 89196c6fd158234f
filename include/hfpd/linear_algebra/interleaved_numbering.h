// hfpd: the interleaved numbering of node unknowns, c g + k for component
// k < c of node g. The solid's displacement DoFs (c = dim), the u-p system
// of the consolidation scene (c = dim + 1) and the Trilinos matrices and
// vectors on them all use it; since deal.II gives each rank one contiguous
// range of nodes, each rank owns one contiguous range of unknowns.
#ifndef hfpd_interleaved_numbering_h
#define hfpd_interleaved_numbering_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/types.h>

namespace hfpd
{
  /// The first node this rank owns (0 if it owns none) of the contiguous
  /// range @p owned_nodes.
  inline dealii::types::global_dof_index
  first_owned(const dealii::IndexSet &owned_nodes)
  {
    return owned_nodes.n_elements() ? owned_nodes.nth_index_in_set(0) : 0;
  }

  /// This rank's unknowns in the numbering with @p components per node.
  inline dealii::IndexSet
  interleaved_owned(const dealii::IndexSet &owned_nodes,
                    const unsigned int      components)
  {
    const auto       first = first_owned(owned_nodes);
    dealii::IndexSet owned(components * owned_nodes.size());
    owned.add_range(components * first,
                    components * (first + owned_nodes.n_elements()));
    return owned;
  }
} // namespace hfpd

#endif
