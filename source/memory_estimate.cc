#include <deal.II/base/mpi.h>

#include <hfpd/errors.h>
#include <hfpd/memory_estimate.h>

#include <cmath>
#include <sstream>
#include <unistd.h>

namespace hfpd
{
  namespace
  {
    // Measured on this code (doc/benchmarks.md): a process holds about
    // 170 MiB of libraries before it builds anything; the flow about
    // 1.2 KB per vertex (matrix, AMG, vectors); a finite element vertex of
    // the solid about 1 KB in 2D and 3 KB in 3D; a PD node about 270 B
    // per family member in 2D (43,681 nodes of Ex. 5: 697 MiB on 2 ranks)
    // and 400 B in 3D (the tangent's 3 x 3 blocks).
    constexpr double bytes_per_rank        = 170. * 1048576.;
    constexpr double bytes_per_vertex      = 1200.;
    constexpr double bytes_per_fe_vertex[] = {0., 0., 1000., 3000.};
    constexpr double bytes_per_bond[]      = {0., 0., 270., 400.};

    // Cells as Scene::create_mesh() makes them (Scene::splits_cell()),
    // without building them. Stops counting at the budget.
    template <int dim>
    double
    count_cells(const Scene<dim> &scene,
                const Point<dim> &low,
                const double      h,
                double           &budget)
    {
      if (budget <= 0)
        return 0;
      Point<dim> high = low;
      for (unsigned int d = 0; d < dim; ++d)
        high[d] += h;
      if (!scene.splits_cell(low, high, h))
        {
          budget -= 1;
          return 1;
        }
      double n = 0;
      for (unsigned int c = 0; c < (1u << dim); ++c)
        {
          Point<dim> child = low;
          for (unsigned int d = 0; d < dim; ++d)
            if (c & (1u << d))
              child[d] += 0.5 * h;
          n += count_cells(scene, child, 0.5 * h, budget);
        }
      return n;
    }
  } // namespace

  template <int dim>
  MemoryEstimate<dim>::MemoryEstimate(const Scene<dim>  &scene,
                                      const bool         with_pd_nodes,
                                      const unsigned int n_ranks)
  {
    double uniform = 1;
    for (unsigned int d = 0; d < dim; ++d)
      uniform *= scene.n_cells[d];
    if (!scene.is_graded())
      cells = uniform;
    else
      {
        const double h      = scene.dx * (1u << scene.coarsening_levels);
        double       budget = max_counted_cells;
        std::array<unsigned int, dim> coarse;
        for (unsigned int d = 0; d < dim; ++d)
          coarse[d] = scene.n_cells[d] >> scene.coarsening_levels;
        for (unsigned int i = 0; i < coarse[0] && budget > 0; ++i)
          for (unsigned int j = 0; j < coarse[1] && budget > 0; ++j)
            for (unsigned int k = 0;
                 k < (dim == 3 ? coarse[dim - 1] : 1u) && budget > 0;
                 ++k)
              {
                Point<dim> low = scene.lower_left;
                low[0] += i * h;
                low[1] += j * h;
                if (dim == 3)
                  low[dim - 1] += k * h;
                cells += count_cells(scene, low, h, budget);
              }
        truncated = budget <= 0;
      }

    // Vertices: about one per cell on the meshes hfpd builds.
    const double vertices = cells;
    if (with_pd_nodes)
      {
        if (scene.is_hybrid())
          {
            double volume = 0;
            for (const auto &[low, high] : scene.growth_region())
              {
                double v = 1;
                for (unsigned int d = 0; d < dim; ++d)
                  v *= (high[d] - low[d]) / scene.dx + 1;
                volume += v;
              }
            pd_nodes = std::min(volume, vertices);
          }
        else
          pd_nodes = vertices;
        const double m = scene.family_radius / scene.dx;
        family         = (dim == 2 ? M_PI * m * m : 4. / 3. * M_PI * m * m * m);
      }
    bytes = n_ranks * bytes_per_rank + vertices * bytes_per_vertex +
            (with_pd_nodes ? (vertices - pd_nodes) * bytes_per_fe_vertex[dim] +
                               pd_nodes * family * bytes_per_bond[dim] :
                             0.);
  }

  template <int dim>
  void
  check_memory(const Scene<dim> &scene,
               const bool        with_pd_nodes,
               const MPI_Comm    comm)
  {
    const MemoryEstimate<dim> estimate(scene,
                                       with_pd_nodes,
                                       Utilities::MPI::n_mpi_processes(comm));
    // The machines' memory: one rank per machine counts its own.
    MPI_Comm machine;
    MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &machine);
    const double own =
      Utilities::MPI::this_mpi_process(machine) == 0 ?
        double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)) :
        0.;
    MPI_Comm_free(&machine);
    const double available = Utilities::MPI::sum(own, comm);
    if (estimate.bytes <= available)
      return;
    std::ostringstream s;
    s.precision(3);
    s << "the scene needs an estimated " << estimate.bytes / 1073741824.
      << " GiB (" << (estimate.truncated ? "at least " : "") << estimate.cells
      << " cells from 'Geometry/Grid spacing dx' = " << scene.dx;
    if (with_pd_nodes)
      s << ", " << estimate.pd_nodes << " PD nodes with " << estimate.family
        << " bonds each";
    s << "), but the machines of this run have " << available / 1073741824.
      << " GiB. Give a larger dx, or a PD zone with 'Geometry/Far-field "
         "coarsening levels' (the estimate is good to about a factor of 2).";
    throw InputError(s.str());
  }

  template struct MemoryEstimate<2>;
  template struct MemoryEstimate<3>;
  template void
  check_memory<2>(const Scene<2> &, const bool, const MPI_Comm);
  template void
  check_memory<3>(const Scene<3> &, const bool, const MPI_Comm);
} // namespace hfpd
