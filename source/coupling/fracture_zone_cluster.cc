#include <deal.II/base/mpi.h>

#include <hfpd/coupling/fracture_zone_cluster.h>

#include <cmath>
#include <set>
#include <vector>

namespace hfpd
{
  template <int dim>
  FractureZoneCluster<dim>
  FractureZoneCluster<dim>::around(
    const Point<dim>                                &seed,
    const parallel::distributed::Triangulation<dim> &tria,
    const DamagePermeabilityCoupling<dim>           &coupling,
    const Point<dim>                                &lower_left,
    const double                                     dx,
    const Cells                                      cells)
  {
    const auto counts = [&](const ElementProperties &e) {
      switch (cells)
        {
          case Cells::fracture:
            return e.zone == Zone::fracture;
          case Cells::fracture_and_transition:
            return e.zone != Zone::reservoir;
          default:
            return e.crack_share == 1.;
        }
    };
    using Index         = std::array<int, dim>;
    const auto index_of = [&](const Point<dim> &x) {
      Index i;
      for (unsigned int d = 0; d < dim; ++d)
        i[d] = static_cast<int>(std::floor((x[d] - lower_left[d]) / dx));
      return i;
    };
    // Every rank gets every fracture cell: the zone is a thin set (a few
    // hundred cells on the paper's 40,000), so this is cheap and keeps the
    // search serial and rank-independent. A hole's cells join the cracks
    // that start at its wall (and the injection point inside it to them)
    // but are not counted: their fluid is the hole's.
    const auto gather = [&](const bool in_hole) {
      std::vector<int> local;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto &e = coupling[cell->active_cell_index()];
            if (in_hole ? e.hole_share > 0 : counts(e) && e.hole_share == 0)
              {
                const Index i = index_of(cell->center());
                local.insert(local.end(), i.begin(), i.end());
              }
          }
      std::set<Index> set;
      for (const auto &part :
           Utilities::MPI::all_gather(tria.get_communicator(), local))
        for (std::size_t k = 0; k + dim <= part.size(); k += dim)
          {
            Index i;
            for (unsigned int d = 0; d < dim; ++d)
              i[d] = part[k + d];
            set.insert(i);
          }
      return set;
    };
    const std::set<Index> fracture = gather(false), hole = gather(true);

    FractureZoneCluster cluster;
    cluster.lower = seed;
    cluster.upper = seed;
    // The start: the seed's cell, or the nearest fracture cell within 2 dx.
    const Index start = index_of(seed);
    Index       first = start;
    bool        found = fracture.count(start) > 0 || hole.count(start) > 0;
    double      best  = 1e300;
    if (!found)
      for (const Index &i : fracture)
        {
          double d2 = 0;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double centre = lower_left[d] + (i[d] + 0.5) * dx;
              d2 += (centre - seed[d]) * (centre - seed[d]);
            }
          if (d2 <= 4 * dx * dx && d2 < best)
            {
              best  = d2;
              first = i;
              found = true;
            }
        }
    if (!found)
      return cluster;

    std::set<Index>    visited = {first};
    std::vector<Index> front   = {first};
    for (unsigned int d = 0; d < dim; ++d)
      {
        cluster.lower[d] = 1e300;
        cluster.upper[d] = -1e300;
      }
    while (!front.empty())
      {
        const Index i = front.back();
        front.pop_back();
        if (fracture.count(i))
          {
            Point<dim> centre;
            for (unsigned int d = 0; d < dim; ++d)
              centre[d] = lower_left[d] + (i[d] + 0.5) * dx;
            cluster.centres.push_back(centre);
            for (unsigned int d = 0; d < dim; ++d)
              {
                cluster.lower[d] =
                  std::min(cluster.lower[d], lower_left[d] + i[d] * dx);
                cluster.upper[d] =
                  std::max(cluster.upper[d], lower_left[d] + (i[d] + 1) * dx);
              }
          }
        // The 3^dim - 1 neighbours through faces, edges and corners.
        const int n_offsets = (dim == 2 ? 9 : 27);
        for (int o = 0; o < n_offsets; ++o)
          {
            Index j   = i;
            int   rem = o;
            for (unsigned int d = 0; d < dim; ++d)
              {
                j[d] += rem % 3 - 1;
                rem /= 3;
              }
            if (j != i && (fracture.count(j) || hole.count(j)) &&
                visited.insert(j).second)
              front.push_back(j);
          }
      }
    cluster.n_cells = cluster.centres.size();
    if (cluster.n_cells == 0) // the hole alone: no crack
      {
        cluster.lower = seed;
        cluster.upper = seed;
      }
    cluster.length = cluster.n_cells * dx;
    return cluster;
  }

  template <int dim>
  std::pair<double, double>
  FractureZoneCluster<dim>::x_extent(
    const parallel::distributed::Triangulation<dim> &tria,
    const DamagePermeabilityCoupling<dim>           &coupling,
    const double                                     dx)
  {
    double lo = 1e300, hi = -1e300;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned() &&
          coupling[cell->active_cell_index()].zone == Zone::fracture &&
          coupling[cell->active_cell_index()].hole_share == 0)
        {
          lo = std::min(lo, cell->center()[0]);
          hi = std::max(hi, cell->center()[0]);
        }
    lo = Utilities::MPI::min(lo, tria.get_communicator());
    hi = Utilities::MPI::max(hi, tria.get_communicator());
    return lo > hi ? std::make_pair(0., 0.) :
                     std::make_pair(lo - 0.5 * dx, hi + 0.5 * dx);
  }

  template struct FractureZoneCluster<2>;
  template struct FractureZoneCluster<3>;
} // namespace hfpd
