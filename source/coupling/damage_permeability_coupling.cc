#include <hfpd/coupling/crack_cut_cells.h>
#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/errors.h>

#include <sstream>

namespace hfpd
{
  template <int dim>
  DamagePermeabilityCoupling<dim>::DamagePermeabilityCoupling(
    const Parameters &prm)
    : c1(prm.fracture.c1)
    , c2(prm.fracture.c2)
    , aperture(prm.fracture.aperture)
    , hole_permeability(prm.fracture.hole_permeability)
    , from_bonds(prm.fracture.aperture_model == ApertureModel::from_bonds)
    , crack_volume(prm.fracture.crack_volume_coupling ==
                   CrackVolumeCoupling::opening)
    , cut_cells(prm.fracture.crack_volume_coupling ==
                CrackVolumeCoupling::cut_cells)
    , law(PermeabilityLaw::create(prm.fracture.permeability_law))
  {
    const auto  &m     = prm.material;
    const double alpha = m.biot_coefficient;
    // Storage of the reservoir, Eq. 2.2.2 with erratum E8: the grain modulus
    // is K_s = K/(1 - alpha), K the drained bulk modulus, so the first term
    // is (alpha - n)(1 - alpha)/K; it vanishes for alpha = 1.
    double storage = m.storage_coefficient;
    if (m.storage_model == StorageModel::biot)
      {
        const double K = m.youngs_modulus / (3. * (1. - 2. * m.poissons_ratio));
        storage        = (alpha - m.porosity) * (1. - alpha) / K +
                  m.porosity / m.fluid_bulk_modulus;
        // A negative 1/M makes the pressure equation a backward diffusion:
        // it blows up wherever the rock is permeable. It means alpha < n
        // with grains softer than the Voigt bound K <= (1 - n) K_s allows.
        if (storage < 0)
          {
            std::ostringstream msg;
            msg << "entries 'Material/Biot coefficient alpha' = " << alpha
                << " and 'Material/Porosity n_r' = " << m.porosity
                << " with 'Storage model' = biot give a negative storage "
                   "1/M = (alpha - n)(1 - alpha)/K + n/K_w = "
                << storage
                << " 1/Pa: the grain modulus K_s = K/(1 - alpha) lies "
                   "below the skeleton's bound K/(1 - n), so Biot's storage "
                   "does not apply. Give alpha >= n_r, or 'Storage model' = "
                   "given with 'Storage coefficient s_r' >= 0 (n_r/K_w = "
                << m.porosity / m.fluid_bulk_modulus
                << " for a matrix that does not couple).";
            throw InputError(msg.str());
          }
      }
    if (m.permeability == 0 && storage == 0)
      throw InputError(
        "entries 'Material/Permeability k_r' = 0 and a reservoir storage of 0 "
        "(from 'Storage model' = " +
        name_of(m.storage_model) +
        "): the pressure of undamaged rock would be undetermined (a singular "
        "matrix). Give k_r > 0, or a storage s_r > 0 (n_r > 0 or alpha < 1 "
        "with 'biot', or 'Storage coefficient s_r' > 0 with 'given').");
    reservoir_properties = {m.permeability, storage, alpha, m.porosity};
    // The crack is filled with fluid: n_f = 1 and alpha_f = 1 (paper
    // Sect. 2.2), so Eq. 2.2.2 leaves 1/K_w for its share of the element.
    fluid_storage = 1. / m.fluid_bulk_modulus;
  }

  template <int dim>
  double
  DamagePermeabilityCoupling<dim>::fracture_indicator(const double phi,
                                                      const double c1,
                                                      const double c2)
  {
    if (phi <= c1)
      return 0.;
    if (phi >= c2)
      return 1.;
    return (phi - c1) / (c2 - c1);
  }

  template <int dim>
  Zone
  DamagePermeabilityCoupling<dim>::zone_of(const double phi,
                                           const double c1,
                                           const double c2)
  {
    if (phi <= c1)
      return Zone::reservoir;
    if (phi >= c2)
      return Zone::fracture;
    return Zone::transition;
  }

  template <int dim>
  ElementProperties
  DamagePermeabilityCoupling<dim>::properties(const double phi,
                                              const double a,
                                              const double h,
                                              const bool   cut) const
  {
    ElementProperties p;
    p.damage           = phi;
    p.aperture         = a;
    p.zone             = zone_of(phi, c1, c2);
    p.chi_f            = fracture_indicator(phi, c1, c2);
    const double chi_r = 1. - p.chi_f;
    const auto  &r     = reservoir_properties;
    p.permeability =
      chi_r * r.permeability + p.chi_f * fracture_permeability(a, h);
    p.storage = chi_r * r.storage + p.chi_f * fracture_storage(a, h);
    // The crack is filled with fluid, alpha_f = 1; without its volume in
    // the balance (the paper's choice), the fracture zone has none.
    p.biot        = p.zone == Zone::fracture && !crack_volume ?
                      0. :
                      chi_r * r.biot + p.chi_f * 1.;
    p.crack_share = p.chi_f;
    if (cut_cells)
      {
        p.biot        = cut ? 1. : r.biot;
        p.crack_share = cut ? 1. : 0.;
        // The cell whose volume takes up the crack's opening conducts along
        // it too: without, a cut cell at the tip that the zones still call
        // rock opens with no way for fluid to reach it, and its pressure
        // falls to a suction of hundreds of MPa.
        if (cut)
          {
            p.permeability = fracture_permeability(a, h);
            p.storage      = fracture_storage(a, h);
          }
      }
    p.porosity = chi_r * r.porosity + p.chi_f * 1.;
    return p;
  }

  template <int dim>
  bool
  DamagePermeabilityCoupling<dim>::update(
    const DoFHandler<dim>               &node_dofs,
    const TrilinosWrappers::MPI::Vector *node_damage,
    const TrilinosWrappers::MPI::Vector *node_aperture,
    const TrilinosWrappers::MPI::Vector *node_cut_masks)
  {
    Assert(!cut_cells || node_cut_masks || !node_damage,
           ExcMessage("'cut cells' needs the nodes' broken-bond masks"));
    const auto &tria = node_dofs.get_triangulation();
    // The first call, or a new mesh, always counts as a change.
    bool changed = cells.size() != tria.n_active_cells();
    if (changed)
      cells.assign(tria.n_active_cells(), ElementProperties());
    std::vector<types::global_dof_index> dofs(
      node_dofs.get_fe().n_dofs_per_cell());
    std::vector<double> masks(dofs.size());
    const bool          new_shares = hole_share.size() != cells.size();
    if (new_shares)
      hole_share.assign(cells.size(), 0.);
    // Ghost cells too: a rank prescribes the crack pressure on every DoF of
    // a fracture-zone cell it sees, so that ranks agree on shared DoFs.
    for (const auto &cell : node_dofs.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(dofs);
          double phi = 0;
          if (node_damage)
            {
              for (const auto dof : dofs)
                phi += (*node_damage)[dof];
              phi /= dofs.size();
            }
          // The element's aperture follows from its nodes (their mean).
          double a = aperture;
          if (from_bonds && node_aperture)
            {
              double sum = 0;
              for (const auto dof : dofs)
                sum += (*node_aperture)[dof];
              a = std::max(aperture, sum / dofs.size());
            }
          bool cut = false;
          if (cut_cells && node_cut_masks)
            {
              for (unsigned int v = 0; v < dofs.size(); ++v)
                masks[v] = (*node_cut_masks)[dofs[v]];
              cut = cell_is_cut<dim>(masks);
            }
          const double h = cell->minimum_vertex_distance();
          // The share of the cell that is a hole's fluid (the cells are
          // axis-aligned: vertex 0 and the last span them).
          double &in_hole = hole_share[cell->active_cell_index()];
          if (new_shares)
            {
              for (const auto &hole : hole_list)
                in_hole += hole.volume_fraction(
                  cell->vertex(0),
                  cell->vertex(GeometryInfo<dim>::vertices_per_cell - 1));
              in_hole = std::min(1., in_hole);
            }
          ElementProperties p = in_hole > 0 ? properties(1., h, h, true) :
                                              properties(phi, a, h, cut);
          if (in_hole > 0)
            {
              p.permeability =
                std::max(hole_permeability, reservoir_properties.permeability);
              p.storage = in_hole * fluid_storage +
                          (1 - in_hole) * reservoir_properties.storage;
              p.hole_share = in_hole;
            }
          ElementProperties &old = cells[cell->active_cell_index()];
          changed = changed || old.permeability != p.permeability ||
                    old.storage != p.storage || old.biot != p.biot;
          old = p;
        }
    // Every rank must take the same decision (rebuild the matrix or not).
    return Utilities::MPI::max(changed ? 1 : 0, tria.get_communicator()) == 1;
  }

  template class DamagePermeabilityCoupling<2>;
  template class DamagePermeabilityCoupling<3>;
} // namespace hfpd
