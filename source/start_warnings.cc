#include <hfpd/elastic_moduli.h>
#include <hfpd/start_warnings.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace hfpd
{
  namespace
  {
    // The lattice nodes within m spacings of a node (its family, without
    // the partial volumes' extra ring).
    unsigned int
    family_members(const unsigned int dim, const double m)
    {
      const int    r     = static_cast<int>(std::floor(m));
      unsigned int count = 0;
      for (int i = -r; i <= r; ++i)
        for (int j = -r; j <= r; ++j)
          for (int k = (dim == 3 ? -r : 0); k <= (dim == 3 ? r : 0); ++k)
            if ((i || j || k) && i * i + j * j + k * k <= m * m + 1e-12)
              ++count;
      return count;
    }
  } // namespace

  template <int dim>
  std::vector<std::string>
  start_warnings(const Scene<dim>                      &scene,
                 const Parameters                      &prm,
                 const bool                             solves_solid,
                 const DamagePermeabilityCoupling<dim> &coupling)
  {
    const ZoneProperties    &reservoir = coupling.reservoir();
    std::vector<std::string> warnings;
    const auto              &m        = prm.material;
    const double             infinity = std::numeric_limits<double>::infinity();

    if (solves_solid && prm.scene.kind == "fluid driven" &&
        prm.fluid_driven.coupling_scheme == CouplingScheme::staggered)
      {
        const double K_dr = drained_bulk_modulus<dim>(m);
        const double tau =
          reservoir.storage > 0 ?
            reservoir.biot * reservoir.biot / (reservoir.storage * K_dr) :
            infinity;
        if (tau > 1)
          {
            std::ostringstream s;
            s << "'Fluid driven/Coupling scheme' = staggered with the "
                 "coupling strength alpha^2/(S K_dr) = "
              << tau
              << " > 1: where the pressure diffuses little over a step, "
                 "the staggered step returns a pressure error about that "
                 "many times larger one step later, and the run can diverge "
                 "(doc/theory_fluid_driven.md section 8). Use 'fixed "
                 "stress' or 'monolithic'.";
            warnings.push_back(s.str());
          }
      }

    // The element diffusion times dx^2 S mu/k: of the rock, and of a crack
    // element when its aperture is given (its k is known before the run).
    const double h = scene.dx;
    const double t_rock =
      reservoir.permeability > 0 ?
        h * h * reservoir.storage * m.fluid_viscosity / reservoir.permeability :
        infinity;
    double      t_e   = t_rock;
    std::string which = "the rock's";
    if (scene.has_cut_bonds() && coupling.given_aperture() > 0)
      {
        const double a       = coupling.given_aperture();
        const double t_crack = h * h * coupling.fracture_storage(a, h) *
                               m.fluid_viscosity /
                               coupling.fracture_permeability(a, h);
        if (t_crack < t_e)
          {
            t_e   = t_crack;
            which = "a crack element's";
          }
      }
    const double dt = prm.time.time_step;
    if (prm.time.theta < 0.75 && dt > t_e)
      {
        std::ostringstream s;
        s << "'Time/Theta' = " << prm.time.theta << " with 'Time step' = " << dt
          << ", " << (t_e > 0 ? dt / t_e : infinity) << " times " << which
          << " diffusion time dx^2 S mu/k = " << t_e
          << " s: after a sudden load or a jump of a pressure the pressure "
             "oscillates from node to node: the shortest mode is multiplied "
             "by about -(1 - theta)/theta per step (-1 for Crank-Nicolson: it "
             "does not decay). Use theta = 1, or a step below t_e where the "
             "load jumps.";
        warnings.push_back(s.str());
      }
    if (prm.time.storage_matrix == StorageMatrix::consistent && dt < t_rock / 6)
      {
        std::ostringstream s;
        s << "'Time/Storage matrix' = consistent with 'Time step' = " << dt
          << ", below a sixth of the rock's diffusion time dx^2 S mu/k_r = "
          << t_rock
          << " s: next to a sudden load (a crack's or a side's pressure) the "
             "pressure undershoots (on Ex. 2 to -47 % of the crack's "
             "pressure, theta = 1), which the consistent storage cannot "
             "prevent at short steps. 'lumped' keeps p within its boundary "
             "and initial values.";
        warnings.push_back(s.str());
      }

    const double ratio = prm.peridynamics.horizon_ratio;
    if ((solves_solid || scene.has_cut_bonds()) && ratio < 2)
      {
        std::ostringstream s;
        s << "'Peridynamics/Horizon ratio m' = " << ratio
          << " < 2: a family of " << family_members(dim, ratio)
          << " nodes. The lattice's direction shows in the crack paths, "
             "the surface effect and the critical stretch from Gc (derived "
             "for a continuous family) are far off; the paper uses m = 3.";
        warnings.push_back(s.str());
      }

    if (solves_solid && m.poissons_ratio > 0.45)
      {
        std::ostringstream s;
        s << "'Material/Poisson's ratio nu' = " << m.poissons_ratio
          << " > 0.45: the PD skeleton is too soft in confined "
             "compression, the more so the larger K/G; on Ex. 1 "
             "(prm/consolidation_1d.prm) the final settlement is 0.6 % off "
             "at nu = 0.3, 8.5 % at 0.45 and 25 % at 0.49 "
             "(doc/stability.md).";
        warnings.push_back(s.str());
      }

    if (dim == 3 && solves_solid && prm.scene.kind == "fluid driven" &&
        prm.fracture.crack_volume_coupling == CrackVolumeCoupling::opening)
      warnings.push_back(
        "'Fracture flow/Crack volume coupling' = opening in 3D: a planar "
        "crack's fracture zone stops short of its edge and its transition "
        "cells count the rock's compression beside it, so the flow takes up "
        "too little of the crack's opening (on tests/scenes/"
        "penny_injection_small.prm the crack's faces enclose 1.4 times the "
        "injected volume, against 1.02 with 'cut cells'). 'cut cells' counts "
        "it in the one layer of cells the crack cuts (doc/theory.md "
        "section 7).");
    return warnings;
  }

  template std::vector<std::string>
  start_warnings<2>(const Scene<2> &,
                    const Parameters &,
                    const bool,
                    const DamagePermeabilityCoupling<2> &);
  template std::vector<std::string>
  start_warnings<3>(const Scene<3> &,
                    const Parameters &,
                    const bool,
                    const DamagePermeabilityCoupling<3> &);
} // namespace hfpd
