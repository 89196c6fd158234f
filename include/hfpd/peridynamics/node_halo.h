// hfpd: the PD nodes of other ranks that lie within reach of this rank's.
#ifndef hfpd_node_halo_h
#define hfpd_node_halo_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// deal.II's ghost layer is one cell deep, the horizon three: so each rank
  /// gathers the bounding boxes of all ranks' owned nodes, inflates them by
  /// the reach (delta for forces and damage, 2 delta for the OSB tangent)
  /// and sends its nodes inside another rank's inflated box to that rank
  /// with Utilities::MPI::some_to_some. Built once per partition.
  template <int dim>
  struct NodeHalo
  {
    std::vector<Point<dim>>              position;
    std::vector<types::global_dof_index> global_index;
    std::vector<double>                  volume;
    std::vector<unsigned int>            owner;

    /// Gather the halo of the owned nodes given in the arguments.
    void
    build(const std::vector<Point<dim>>              &owned_position,
          const std::vector<types::global_dof_index> &owned_index,
          const std::vector<double>                  &owned_volume,
          const double                                reach,
          const MPI_Comm                              comm);
  };
} // namespace hfpd

#endif
