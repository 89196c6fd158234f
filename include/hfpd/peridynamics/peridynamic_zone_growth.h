// hfpd: a PD zone that grows with the crack. Finite element vertices
// become PD nodes before the damage reaches them: around every node that
// has damage, or an intact bond stretched beyond a fraction of s_c, the
// vertices of a box a few horizons wide turn PD. The boxes are decided on
// the lattice of spacing dx from the gathered trigger nodes in a fixed
// order, so the zone is the same on any number of ranks.
#ifndef hfpd_peridynamic_zone_growth_h
#define hfpd_peridynamic_zone_growth_h

#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/solid_parameters.h>

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class PeridynamicZoneGrowth
  {
  public:
    using Box = std::pair<Point<dim>, Point<dim>>;

    PeridynamicZoneGrowth(PeridynamicSolid<dim>       &solid,
                          const PeridynamicParameters &prm,
                          const double                 critical_stretch);

    /// Turn PD the vertices near the nodes that call for it under @p u
    /// (dim values per local node, halo filled): solid.peridynamic changes
    /// on every rank alike. Returns the vertices switched over all ranks.
    /// Throws NumericalError, naming @p step, @p t and the place, when the
    /// zone would leave 'Peridynamics/PD zone growth margin'. Collective.
    types::global_dof_index
    grow(const std::vector<double> &u, const unsigned int step, const double t);

    /// Grow the zone by @p boxes (grown_boxes() of a checkpointed run):
    /// the zone is the one that run had. Collective.
    types::global_dof_index
    restore(const std::vector<Box> &boxes);

    /// Where the growth region must widen before the zone reaches its
    /// edge: once a grown box lies within half the margin of it (per
    /// axis), the bounding box of all grown boxes widened by the margin,
    /// clipped to the domain; none while every box is clear of the edge.
    /// The same on every rank.
    std::optional<Box>
    region_extension() const;

    /// The boxes the zone has grown by, in the order they were added.
    const std::vector<Box> &
    grown_boxes() const
    {
      return grown;
    }

  private:
    /// Turn PD the local nodes in the zone that are not yet; returns how
    /// many over all ranks. Collective.
    types::global_dof_index
    switch_nodes();

    /// Whether the solid is PD at the lattice point @p p: in the scene's
    /// zone or a grown box.
    bool
    is_peridynamic(const Point<dim> &p) const;

    /// Visit the lattice points of @p box (spacing dx from the domain's
    /// corner) until @p stop returns true; returns that point, if any.
    template <typename Predicate>
    std::optional<Point<dim>>
    for_each_lattice_point(const Box &box, const Predicate &stop) const;

    /// The index of lattice point @p p in lattice_peridynamic (none
    /// outside the growth region's bounding box).
    std::optional<std::size_t>
    lattice_index(const Point<dim> &p) const;

    PeridynamicSolid<dim> &solid;
    const double           half_width;
    const double           stretch_limit;
    std::vector<Box>       growth_region;
    std::vector<Box>       grown;
    /// The grown boxes region_extension() has found clear of the edge.
    mutable std::size_t n_clear = 0;
    /// Owned nodes whose box is PD already: they need no more looks.
    std::vector<bool> settled;
    /// Whether each lattice point of the growth region's bounding box is
    /// PD (the same on every rank): the zone at a glance.
    std::array<long, dim>     lattice_first, lattice_count;
    std::vector<std::uint8_t> lattice_peridynamic;
  };
} // namespace hfpd

#endif
