#include <deal.II/base/mpi.h>

#include <hfpd/errors.h>
#include <hfpd/peridynamics/peridynamic_zone_growth.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hfpd
{
  template <int dim>
  PeridynamicZoneGrowth<dim>::PeridynamicZoneGrowth(
    PeridynamicSolid<dim>       &solid,
    const PeridynamicParameters &prm,
    const double                 critical_stretch)
    : solid(solid)
    , half_width(prm.zone_growth_radius * solid.scene_of().horizon)
    , stretch_limit(prm.zone_growth_stretch * critical_stretch)
    , growth_region(solid.scene_of().growth_region())
    , settled(solid.n_owned_nodes(), false)
  {
    // The lattice flags cover the bounding box of the growth region: a
    // grown box never leaves it.
    const auto &scene  = solid.scene_of();
    Box         bounds = growth_region.at(0);
    for (const auto &[low, high] : growth_region)
      for (unsigned int d = 0; d < dim; ++d)
        {
          bounds.first[d]  = std::min(bounds.first[d], low[d]);
          bounds.second[d] = std::max(bounds.second[d], high[d]);
        }
    std::size_t n = 1;
    for (unsigned int d = 0; d < dim; ++d)
      {
        lattice_first[d] = static_cast<long>(
          std::ceil((bounds.first[d] - scene.lower_left[d]) / scene.dx - 1e-8));
        lattice_count[d] =
          static_cast<long>(std::floor(
            (bounds.second[d] - scene.lower_left[d]) / scene.dx + 1e-8)) -
          lattice_first[d] + 1;
        n *= lattice_count[d];
      }
    lattice_peridynamic.assign(n, 0);
    for_each_lattice_point(bounds, [&](const Point<dim> &p) {
      lattice_peridynamic[*lattice_index(p)] = scene.is_peridynamic(p);
      return false;
    });
  }

  template <int dim>
  std::optional<std::size_t>
  PeridynamicZoneGrowth<dim>::lattice_index(const Point<dim> &p) const
  {
    const auto &scene = solid.scene_of();
    std::size_t index = 0;
    for (int d = dim - 1; d >= 0; --d)
      {
        const long k = std::lround((p[d] - scene.lower_left[d]) / scene.dx) -
                       lattice_first[d];
        if (k < 0 || k >= lattice_count[d])
          return {};
        index = index * lattice_count[d] + k;
      }
    return index;
  }

  template <int dim>
  bool
  PeridynamicZoneGrowth<dim>::is_peridynamic(const Point<dim> &p) const
  {
    if (const auto index = lattice_index(p))
      return lattice_peridynamic[*index];
    return solid.scene_of().is_peridynamic(p);
  }

  template <int dim>
  template <typename Predicate>
  std::optional<Point<dim>>
  PeridynamicZoneGrowth<dim>::for_each_lattice_point(
    const Box       &box,
    const Predicate &stop) const
  {
    const auto           &scene = solid.scene_of();
    std::array<long, dim> first, count;
    std::array<long, dim> k{};
    for (unsigned int d = 0; d < dim; ++d)
      {
        first[d] = static_cast<long>(
          std::ceil((box.first[d] - scene.lower_left[d]) / scene.dx - 1e-8));
        const long last = static_cast<long>(
          std::floor((box.second[d] - scene.lower_left[d]) / scene.dx + 1e-8));
        count[d] = std::max(0L, last - first[d] + 1);
        if (count[d] == 0)
          return {};
      }
    while (true)
      {
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = scene.lower_left[d] + (first[d] + k[d]) * scene.dx;
        if (stop(p))
          return p;
        unsigned int d = 0;
        for (; d < dim; ++d)
          if (++k[d] < count[d])
            break;
          else
            k[d] = 0;
        if (d == dim)
          return {};
      }
  }

  template <int dim>
  types::global_dof_index
  PeridynamicZoneGrowth<dim>::grow(const std::vector<double> &u,
                                   const unsigned int         step,
                                   const double               t)
  {
    const auto    &scene = solid.scene_of();
    Tensor<1, dim> half_widths;
    for (unsigned int d = 0; d < dim; ++d)
      half_widths[d] = half_width;
    const auto box_near = [&](const Point<dim> &c) {
      return scene.widened(c, c, half_widths);
    };
    const auto not_peridynamic = [&](const Point<dim> &p) {
      return !is_peridynamic(p);
    };

    // The owned nodes that call for growth and whose box is not PD yet (a
    // box once PD stays so: the zone only grows).
    std::vector<double> calls;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        if (settled[i])
          continue;
        const bool damaged = solid.damage[i] > 0;
        if (!damaged && solid.largest_intact_stretch_of(i, u) <= stretch_limit)
          continue;
        const Box box = box_near(solid.position[i]);
        if (!for_each_lattice_point(box, not_peridynamic))
          {
            settled[i] = true;
            continue;
          }
        for (unsigned int d = 0; d < dim; ++d)
          calls.push_back(solid.position[i][d]);
      }

    // Every rank adds the same boxes: the callers' positions, gathered and
    // sorted, each taken if its box still has a vertex that is not PD.
    std::vector<Point<dim>> centres;
    for (const auto &part :
         Utilities::MPI::all_gather(solid.communicator(), calls))
      for (std::size_t k = 0; k + dim <= part.size(); k += dim)
        {
          Point<dim> c;
          for (unsigned int d = 0; d < dim; ++d)
            c[d] = part[k + d];
          centres.push_back(c);
        }
    std::sort(centres.begin(),
              centres.end(),
              [](const Point<dim> &a, const Point<dim> &b) {
                for (unsigned int d = 0; d < dim; ++d)
                  if (a[d] != b[d])
                    return a[d] < b[d];
                return false;
              });
    const double tolerance     = 1e-8 * scene.dx;
    const auto   out_of_margin = [&](const Point<dim> &p) {
      return !Scene<dim>::in_boxes(growth_region, p, tolerance);
    };
    for (const auto &c : centres)
      {
        const Box box = box_near(c);
        if (!for_each_lattice_point(box, not_peridynamic))
          continue;
        if (const auto p = for_each_lattice_point(box, out_of_margin))
          {
            std::ostringstream s;
            s << "step " << step << ", t = " << t
              << " s: the PD zone must grow to (";
            for (unsigned int d = 0; d < dim; ++d)
              s << (d ? ", " : "") << (*p)[d];
            s << "), within " << half_width << " m of the node at (";
            for (unsigned int d = 0; d < dim; ++d)
              s << (d ? ", " : "") << c[d];
            s << "), which has damage or a bond stretched beyond "
              << stretch_limit
              << ", but that lies beyond 'Peridynamics/PD zone growth "
                 "margin' = "
              << scene.zone_growth_margin_text
              << " m; widen the margin or the PD zone.";
            throw NumericalError(s.str());
          }
        grown.push_back(box);
        for_each_lattice_point(box, [&](const Point<dim> &p) {
          lattice_peridynamic[*lattice_index(p)] = 1;
          return false;
        });
      }

    return switch_nodes();
  }

  template <int dim>
  std::optional<typename PeridynamicZoneGrowth<dim>::Box>
  PeridynamicZoneGrowth<dim>::region_extension() const
  {
    const auto &scene = solid.scene_of();
    // Widened by @p share of the margin on every side, clipped.
    const auto widened = [&](const Box &box, const double share) {
      return scene.widened(box.first,
                           box.second,
                           share * scene.zone_growth_margin);
    };
    const double tolerance = 1e-8 * scene.dx;
    const auto   outside   = [&](const Point<dim> &p) {
      return !Scene<dim>::in_boxes(growth_region, p, tolerance);
    };
    // A box found clear stays so: the region only widens.
    while (n_clear < grown.size() &&
           !for_each_lattice_point(widened(grown[n_clear], 0.5), outside))
      ++n_clear;
    if (n_clear == grown.size())
      return {};
    Box bounds = grown.front();
    for (const auto &[low, high] : grown)
      for (unsigned int d = 0; d < dim; ++d)
        {
          bounds.first[d]  = std::min(bounds.first[d], low[d]);
          bounds.second[d] = std::max(bounds.second[d], high[d]);
        }
    return widened(bounds, 1.0);
  }

  template <int dim>
  types::global_dof_index
  PeridynamicZoneGrowth<dim>::switch_nodes()
  {
    std::size_t switched = 0;
    for (std::size_t i = 0; i < solid.n_local_nodes(); ++i)
      if (!solid.peridynamic[i] && is_peridynamic(solid.position[i]))
        {
          solid.peridynamic[i] = 1;
          switched += (i < solid.n_owned_nodes());
        }
    return Utilities::MPI::sum<types::global_dof_index>(switched,
                                                        solid.communicator());
  }

  template <int dim>
  types::global_dof_index
  PeridynamicZoneGrowth<dim>::restore(const std::vector<Box> &boxes)
  {
    // The boxes the constructor grew are the first of @p boxes.
    grown.clear();
    for (const auto &box : boxes)
      {
        grown.push_back(box);
        for_each_lattice_point(box, [&](const Point<dim> &p) {
          lattice_peridynamic[*lattice_index(p)] = 1;
          return false;
        });
      }
    return switch_nodes();
  }

  template class PeridynamicZoneGrowth<2>;
  template class PeridynamicZoneGrowth<3>;
} // namespace hfpd
