// hfpd: the crack that grew from an injection point, measured on the
// fracture zone: the fracture-zone cells connected to the point (through
// faces and corners, so that an inclined or branching crack stays one
// piece), gathered over all ranks.
//
// The fracture zone of a crack is one element row wide (c1 = 0.2,
// c2 = 0.35; physics.md section 2), so the cluster's cell count times dx
// is the length of all its branches together; its bounding box gives the
// tips of the branches that run along the axes (the two wings of a
// straight crack: x_min and x_max). Natural cracks the injected crack has
// reached belong to the cluster; those it has not reached do not.
#ifndef hfpd_fracture_zone_cluster_h
#define hfpd_fracture_zone_cluster_h

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>

#include <hfpd/coupling/damage_permeability_coupling.h>

#include <array>
#include <utility>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  struct FractureZoneCluster
  {
    /// Which cells a cluster gathers.
    enum class Cells
    {
      /// the fracture zone's
      fracture,
      /// the fracture and transition zones': in 3D a planar crack's nodes
      /// reach a damage of 0.38 only (m = 3: the share of a family beyond a
      /// plane half a cell away), barely above c2 = 0.35, so that its
      /// fracture zone stops short of its front, where half its crossing
      /// bonds are broken (damage about c1 = 0.2)
      fracture_and_transition,
      /// those whose volumetric term is the crack's alone (crack_share 1):
      /// the fracture zone's, or with 'Crack volume coupling = cut cells'
      /// the cells the crack cuts
      crack
    };

    unsigned int n_cells = 0;
    double       length  = 0; // n_cells dx [m]
    /// Bounding box over the cluster's cells (their outer faces) [m].
    Point<dim> lower, upper;
    /// The cluster's cell centres, the same on every rank.
    std::vector<Point<dim>> centres;

    /// The cluster of @p coupling's fracture-zone cells that contains the
    /// cell of @p seed (or, if that cell is not fracture, the nearest
    /// fracture cell within 2 dx). Empty (n_cells = 0, box at the seed) if
    /// there is none. A uniform grid of spacing @p dx from @p lower_left.
    /// @p cells says which cells count (the fracture zone's, by default).
    /// A hole's cells connect the cluster (a crack from a wellbore's wall,
    /// the injection point inside the hole) but are not counted.
    static FractureZoneCluster
    around(const Point<dim>                                &seed,
           const parallel::distributed::Triangulation<dim> &tria,
           const DamagePermeabilityCoupling<dim>           &coupling,
           const Point<dim>                                &lower_left,
           const double                                     dx,
           const Cells cells = Cells::fracture);

    /// The x extent [min, max] of all fracture-zone cells (not a hole's)
    /// over all ranks,
    /// to the outer faces of the outermost cells; (0, 0) if there is none.
    static std::pair<double, double>
    x_extent(const parallel::distributed::Triangulation<dim> &tria,
             const DamagePermeabilityCoupling<dim>           &coupling,
             const double                                     dx);
  };
} // namespace hfpd

#endif
