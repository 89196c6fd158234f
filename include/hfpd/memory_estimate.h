// hfpd: what a scene will need in memory, estimated from its cell and bond
// counts before anything is built, so that a grid too large for the machine
// is refused with the numbers instead of growing until the system stops it.
#ifndef hfpd_memory_estimate_h
#define hfpd_memory_estimate_h

#include <hfpd/scene.h>

#include <mpi.h>

namespace hfpd
{
  template <int dim>
  struct MemoryEstimate
  {
    /// The mesh's cells, counted the way Scene::create_mesh() refines.
    double cells = 0;
    /// Whether the count stopped at max_counted_cells (there are more).
    bool truncated = false;
    /// The PD nodes: every vertex, or those in the PD zone and its margin.
    double pd_nodes = 0;
    /// The members of a PD node's family.
    double family = 0;
    /// Bytes over all ranks.
    double bytes = 0;

    /// The count stops here: a mesh this large is refused on any machine
    /// this code is run on, and counting further would take long itself.
    static constexpr double max_counted_cells = 2e7;

    /// @p with_pd_nodes: the scene creates PD nodes (a solid or cracks).
    MemoryEstimate(const Scene<dim>  &scene,
                   const bool         with_pd_nodes,
                   const unsigned int n_ranks);
  };

  /// Throws InputError when the estimate exceeds the physical memory of the
  /// machines the ranks of @p comm run on, naming the counts and the entries
  /// that decide them.
  template <int dim>
  void
  check_memory(const Scene<dim> &scene,
               const bool        with_pd_nodes,
               const MPI_Comm    comm);
} // namespace hfpd

#endif
