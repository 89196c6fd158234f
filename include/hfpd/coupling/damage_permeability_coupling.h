// hfpd: from PD damage to the flow properties of each element.
//
// Each step: node damage -> element damage (mean of the cell's vertices) ->
// zone (reservoir phi <= c1, fracture phi >= c2, transition between; paper
// Sect. 2.2) -> permeability, storage, Biot coefficient and porosity by the
// linear indicator functions of Eqs. 2.2.4-2.2.6.
#ifndef hfpd_damage_permeability_coupling_h
#define hfpd_damage_permeability_coupling_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupling/permeability_law.h>
#include <hfpd/parameters.h>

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
    Zone   zone         = Zone::reservoir;
    double chi_f        = 0; // fracture indicator; chi_r = 1 - chi_f
    double permeability = 0; // [m^2]
    double storage      = 0; // [1/Pa]
    double biot         = 0;
    double porosity     = 0;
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
    properties(const double phi, const double aperture, const double h) const;

    /// Recompute every locally owned cell's properties from the ghosted Q1
    /// node-damage field (zero damage everywhere if @p node_damage is null).
    /// Returns whether anything changed.
    bool
    update(const DoFHandler<dim>               &node_dofs,
           const TrilinosWrappers::MPI::Vector *node_damage);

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

    double
    fracture_permeability(const double h) const
    {
      return law->permeability(aperture, h);
    }

    double
    fracture_storage() const
    {
      return fracture_properties_storage;
    }

  private:
    double                           c1, c2;
    double                           aperture;
    ZoneProperties                   reservoir_properties;
    double                           fracture_properties_storage;
    std::unique_ptr<PermeabilityLaw> law;
    std::vector<ElementProperties>   cells;
  };
} // namespace hfpd

#endif
