#include <deal.II/base/mpi.templates.h>

#include <hfpd/peridynamics/node_halo.h>

#include <limits>
#include <map>

namespace hfpd
{
  template <int dim>
  void
  NodeHalo<dim>::build(const std::vector<Point<dim>> &owned_position,
                       const std::vector<types::global_dof_index> &owned_index,
                       const std::vector<double>                  &owned_volume,
                       const double                                reach,
                       const MPI_Comm                              comm)
  {
    position.clear();
    global_index.clear();
    volume.clear();
    owner.clear();
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    if (n_ranks == 1)
      return;
    const unsigned int my_rank = Utilities::MPI::this_mpi_process(comm);

    // Bounding box of the owned nodes, as 2 dim numbers: min..., max....
    std::vector<double> box(2 * dim);
    for (unsigned int d = 0; d < dim; ++d)
      {
        box[d]       = std::numeric_limits<double>::max();
        box[dim + d] = -std::numeric_limits<double>::max();
      }
    for (const auto &p : owned_position)
      for (unsigned int d = 0; d < dim; ++d)
        {
          box[d]       = std::min(box[d], p[d]);
          box[dim + d] = std::max(box[dim + d], p[d]);
        }
    const std::vector<std::vector<double>> boxes =
      Utilities::MPI::all_gather(comm, box);

    // Per destination rank: x (dim numbers), global index, volume.
    std::map<unsigned int, std::vector<double>> send;
    const double                                slack = reach * (1 + 1e-10);
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        if (r == my_rank || boxes[r][0] > boxes[r][dim])
          continue; // self, or a rank without nodes
        std::vector<double> &buffer = send[r];
        for (std::size_t i = 0; i < owned_position.size(); ++i)
          {
            bool inside = true;
            for (unsigned int d = 0; d < dim; ++d)
              inside = inside && owned_position[i][d] >= boxes[r][d] - slack &&
                       owned_position[i][d] <= boxes[r][dim + d] + slack;
            if (!inside)
              continue;
            for (unsigned int d = 0; d < dim; ++d)
              buffer.push_back(owned_position[i][d]);
            buffer.push_back(static_cast<double>(owned_index[i]));
            buffer.push_back(owned_volume[i]);
          }
      }
    const auto received = Utilities::MPI::some_to_some(comm, send);
    for (const auto &[rank, buffer] : received)
      for (std::size_t k = 0; k + dim + 1 < buffer.size() + 0; k += dim + 2)
        {
          Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = buffer[k + d];
          position.push_back(p);
          global_index.push_back(
            static_cast<types::global_dof_index>(buffer[k + dim]));
          volume.push_back(buffer[k + dim + 1]);
          owner.push_back(rank);
        }
  }

  template struct NodeHalo<2>;
  template struct NodeHalo<3>;
} // namespace hfpd
