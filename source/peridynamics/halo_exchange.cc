#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/peridynamics/halo_exchange.h>

namespace hfpd
{
  void
  HaloExchange::reinit(const IndexSet                             &owned_dofs,
                       const std::vector<types::global_dof_index> &index,
                       const std::size_t n_owned_nodes,
                       const MPI_Comm    mpi_comm)
  {
    owned        = owned_dofs;
    global_index = index;
    n_owned      = n_owned_nodes;
    comm         = mpi_comm;
    layouts.clear();
  }

  // Layouts are built on first use for each number of components (1 for
  // pressure, dim for displacement).
  const HaloExchange::Layout &
  HaloExchange::layout(const unsigned int c) const
  {
    if (layouts.size() <= c)
      layouts.resize(c + 1);
    if (!layouts[c])
      {
        auto           l       = std::make_unique<Layout>();
        const IndexSet owned_c = interleaved_owned(owned, c);
        IndexSet       ghost_c(c * owned.size());
        std::vector<types::global_dof_index> ghosts;
        for (std::size_t i = n_owned; i < global_index.size(); ++i)
          for (unsigned int d = 0; d < c; ++d)
            ghosts.push_back(c * global_index[i] + d);
        std::sort(ghosts.begin(), ghosts.end());
        ghost_c.add_indices(ghosts.begin(), ghosts.end());
        l->partitioner =
          std::make_shared<Utilities::MPI::Partitioner>(owned_c, ghost_c, comm);
        l->buffer.reinit(l->partitioner);
        for (std::size_t i = 0; i < global_index.size(); ++i)
          for (unsigned int d = 0; d < c; ++d)
            (i < n_owned ? l->owned_slot : l->halo_slot)
              .push_back(
                l->partitioner->global_to_local(c * global_index[i] + d));
        layouts[c] = std::move(l);
      }
    return *layouts[c];
  }

  void
  HaloExchange::update(std::vector<double> &values, const unsigned int c) const
  {
    // Every rank takes part: one without a halo may still send.
    if (Utilities::MPI::n_mpi_processes(comm) == 1)
      return;
    const Layout &l = layout(c);
    for (std::size_t k = 0; k < l.owned_slot.size(); ++k)
      l.buffer.local_element(l.owned_slot[k]) = values[k];
    l.buffer.update_ghost_values();
    for (std::size_t k = 0; k < l.halo_slot.size(); ++k)
      values[c * n_owned + k] = l.buffer.local_element(l.halo_slot[k]);
  }
} // namespace hfpd
