// hfpd: copy node values from their owners to the ranks that hold the nodes
// in their PD halo.
#ifndef hfpd_halo_exchange_h
#define hfpd_halo_exchange_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/types.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// Node fields live in local arrays: owned nodes first (in particle
  /// order), then the halo. An exchange writes the halo part from the owners'
  /// values through a LinearAlgebra::distributed::Vector whose ghosts are the
  /// halo, so each update is one point-to-point message per neighbour rank.
  /// Fields with c components store node i's values at [c i, c i + c); their
  /// global index is c g + d, g the node's Q1 DoF index.
  class HaloExchange
  {
  public:
    /// @p owned: the scalar Q1 DoFs owned here (a contiguous range, as
    /// deal.II numbers them); @p global_index: of every local node.
    void
    reinit(const IndexSet                             &owned,
           const std::vector<types::global_dof_index> &global_index,
           const std::size_t                           n_owned,
           const MPI_Comm                              comm);

    /// Fill the halo entries of @p values (c = @p components per node).
    void
    update(std::vector<double> &values, const unsigned int components) const;

  private:
    struct Layout
    {
      std::shared_ptr<Utilities::MPI::Partitioner> partitioner;
      std::vector<unsigned int> owned_slot; // local element of owned values
      std::vector<unsigned int> halo_slot;  // local element of halo values
      mutable LinearAlgebra::distributed::Vector<double> buffer;
    };
    const Layout &
    layout(const unsigned int components) const;

    IndexSet                                     owned;
    std::vector<types::global_dof_index>         global_index;
    std::size_t                                  n_owned = 0;
    MPI_Comm                                     comm    = MPI_COMM_SELF;
    mutable std::vector<std::unique_ptr<Layout>> layouts; // by components
  };
} // namespace hfpd

#endif
