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
  start_warnings(const Scene<dim>     &scene,
                 const Parameters     &prm,
                 const bool            solves_solid,
                 const ZoneProperties &reservoir)
  {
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
                 "many times larger one step later, and the run diverges "
                 "(doc/theory_fluid_driven.md section 8). Use 'fixed "
                 "stress' or 'monolithic'.";
            warnings.push_back(s.str());
          }
      }

    if (prm.time.theta < 0.75 && reservoir.permeability > 0)
      {
        const double t_e = scene.dx * scene.dx * reservoir.storage *
                           m.fluid_viscosity / reservoir.permeability;
        const double dt = prm.time.time_step;
        if (dt > t_e)
          {
            std::ostringstream s;
            s << "'Time/Theta' = " << prm.time.theta
              << " with 'Time step' = " << dt << ", "
              << (t_e > 0 ? dt / t_e : infinity)
              << " times the element diffusion time dx^2 S mu/k_r = " << t_e
              << " s: after a sudden load or a jump of a boundary pressure "
                 "the pressure oscillates from node to node: the "
                 "shortest mode is multiplied by about -(1 - theta)/theta "
                 "per step (-1 for Crank-Nicolson: it does not decay). Use "
                 "theta = 1, or a step below t_e where the load jumps.";
            warnings.push_back(s.str());
          }
      }

    const double ratio = prm.peridynamics.horizon_ratio;
    if ((solves_solid || scene.has_cracks()) && ratio < 2)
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
          << " > 0.45: the PD skeleton loses stiffness at its surfaces the "
             "more, the larger K/G is; on Ex. 1 (prm/consolidation_1d.prm) "
             "the final settlement is 0.6 % off at nu = 0.3, 8.5 % at 0.45 "
             "and 25 % at 0.49 (doc/stability.md).";
        warnings.push_back(s.str());
      }
    return warnings;
  }

  template std::vector<std::string>
  start_warnings<2>(const Scene<2> &,
                    const Parameters &,
                    const bool,
                    const ZoneProperties &);
  template std::vector<std::string>
  start_warnings<3>(const Scene<3> &,
                    const Parameters &,
                    const bool,
                    const ZoneProperties &);
} // namespace hfpd
