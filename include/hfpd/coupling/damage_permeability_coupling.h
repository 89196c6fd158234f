// hfpd: from PD damage to the flow properties of each element.
//
// Each step: node damage -> element damage (mean of the cell's vertices) ->
// zone (reservoir phi <= c1, fracture phi >= c2, transition between; paper
// Sect. 2.2) -> permeability, storage, Biot coefficient and porosity by the
// linear indicator functions of Eqs. 2.2.4-2.2.6. The crack aperture is
// either given ('Aperture model = given') or the mean of the element's
// node apertures from broken bonds (paper Algorithm 1, crack_aperture.h).
#ifndef hfpd_damage_permeability_coupling_h
#define hfpd_damage_permeability_coupling_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupling/permeability_law.h>
#include <hfpd/hole.h>
#include <hfpd/parameters.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  enum class Zone : unsigned char
  {
    reservoir  = 0,
    transition = 1,
    fracture   = 2
  };

  /// Flow properties of one element.
  struct ElementProperties
  {
    double damage       = 0;
    double aperture     = 0; // [m]
    Zone   zone         = Zone::reservoir;
    double chi_f        = 0; // fracture indicator; chi_r = 1 - chi_f
    double permeability = 0; // [m^2]
    double storage      = 0; // [1/Pa]
    double biot         = 0;
    double porosity     = 0;
    /// The share of the volumetric term that is the crack's opening rather
    /// than the rock's strain: chi_f, or with 'Crack volume coupling = cut
    /// cells' 1 in a cut cell (crack_cut_cells.h) and 0 elsewhere.
    double crack_share = 0;
    /// The cell's share in the holes ('Geometry/Holes'): a hole's fluid,
    /// not a crack's, so the crack's measures skip such cells.
    double hole_share = 0;
  };

  /// Properties of one zone, the end points of the interpolation.
  struct ZoneProperties
  {
    double permeability;
    double storage;
    double biot;
    double porosity;
  };

  template <int dim>
  class DamagePermeabilityCoupling
  {
  public:
    DamagePermeabilityCoupling(const Parameters &prm);

    /// The fracture indicator chi_f(phi) of Eq. 2.2.6 (0 in the reservoir,
    /// 1 in the fracture zone) and the zone of phi.
    static double
    fracture_indicator(const double phi, const double c1, const double c2);
    static Zone
    zone_of(const double phi, const double c1, const double c2);

    /// Interpolated properties for element damage phi, aperture a and
    /// element width h.
    ElementProperties
    properties(const double phi,
               const double aperture,
               const double h,
               const bool   cut = false) const;

    /// Recompute every locally owned cell's properties from the ghosted Q1
    /// node-damage field (zero damage everywhere if @p node_damage is null)
    /// and, with 'Aperture model = from bonds', the ghosted node apertures
    /// @p node_aperture, and with 'Crack volume coupling = cut cells' the
    /// ghosted masks of broken neighbour bonds @p node_cut_masks
    /// (compute_broken_neighbour_masks). Returns whether anything changed.
    bool
    update(const DoFHandler<dim>               &node_dofs,
           const TrilinosWrappers::MPI::Vector *node_damage,
           const TrilinosWrappers::MPI::Vector *node_aperture  = nullptr,
           const TrilinosWrappers::MPI::Vector *node_cut_masks = nullptr);

    /// The holes ('Geometry/Holes'): a cell that reaches into one holds
    /// its fluid (damage 1, aperture h, 'Hole permeability', the crack's
    /// Biot coefficient 1, and the storage f/K_w + (1 - f) s_r of its share
    /// f in the hole), so that fluid injected into a hole fills it at one
    /// pressure, its volume pi a^2 K_w per pascal, and its wall's motion
    /// takes up the rest.
    void
    set_holes(const std::vector<Hole<dim>> &holes)
    {
      hole_list = holes;
      hole_share.clear(); // taken again on the next update()
    }

    /// Whether the crack's volume is counted in the cells it cuts ('Crack
    /// volume coupling = cut cells'), which needs the masks in update().
    bool
    counts_cut_cells() const
    {
      return cut_cells;
    }

    /// Whether the aperture comes from the broken bonds (Algorithm 1).
    bool
    aperture_from_bonds() const
    {
      return from_bonds;
    }

    /// Indexed by active_cell_index(); valid on locally owned cells.
    const ElementProperties &
    operator[](const unsigned int active_cell_index) const
    {
      return cells[active_cell_index];
    }

    const ZoneProperties &
    reservoir() const
    {
      return reservoir_properties;
    }

    /// k_f of a fracture element of width h with aperture a. A crack never
    /// makes rock less permeable: k_f >= k_r, so that a closed crack
    /// (a = 0) does not seal its element.
    double
    fracture_permeability(const double a, const double h) const
    {
      return std::max(law->permeability(a, h),
                      reservoir_properties.permeability);
    }

    /// s_f = f/K_w + (1 - f) s_r, f the law's fluid fraction of the element.
    double
    fracture_storage(const double a, const double h) const
    {
      const double f = law->fluid_fraction(a, h);
      return f * fluid_storage + (1. - f) * reservoir_properties.storage;
    }

    /// The given aperture ('Aperture a'); with 'from bonds', the smallest
    /// aperture an element is given (a closed crack's hydraulic aperture).
    double
    given_aperture() const
    {
      return aperture;
    }

  private:
    double c1, c2;
    double aperture;
    double hole_permeability;
    bool   from_bonds;
    /// 'Crack volume coupling = opening': alpha = 1 in the fracture zone.
    bool crack_volume;
    /// 'Crack volume coupling = cut cells': alpha = 1 in the cut cells.
    bool                             cut_cells;
    ZoneProperties                   reservoir_properties;
    double                           fluid_storage; // 1/K_w
    std::unique_ptr<PermeabilityLaw> law;
    std::vector<ElementProperties>   cells;
    std::vector<Hole<dim>>           hole_list;
    /// Per active cell, its share in the holes: fixed by the mesh, so
    /// sampled once per mesh, not every step.
    std::vector<double> hole_share;
  };
} // namespace hfpd

#endif
