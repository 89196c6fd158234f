// hfpd: the warnings a run prints once at its start, where a limit is a
// property of the method rather than a defect of the input: the run goes
// on, and the warning names the number that decides it and what to change
// (doc/stability.md explains each).
#ifndef hfpd_start_warnings_h
#define hfpd_start_warnings_h

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/scene.h>

#include <string>
#include <vector>

namespace hfpd
{
  /// The start warnings of a scene: @p solves_solid, whether its kind
  /// solves a quasi-static solid; @p coupling, the rock's and a given
  /// crack's flow properties.
  ///  - the paper's staggered scheme with a coupling strength
  ///    alpha^2/(S K_dr) above 1 (it amplifies a pressure error each step);
  ///  - theta < 0.75 with a step above an element diffusion time
  ///    dx^2 S mu/k, of the rock or of a crack of given aperture
  ///    (Crank-Nicolson rings after a sudden load);
  ///  - the consistent storage matrix with a step below a sixth of the
  ///    rock's element diffusion time (the pressure undershoots next to a
  ///    sudden load);
  ///  - a horizon ratio m below 2 (families of a few nodes);
  ///  - a Poisson's ratio above 0.45 (the PD skeleton's volumetric
  ///    stiffness falls off at the surfaces ever more as K/G grows).
  template <int dim>
  std::vector<std::string>
  start_warnings(const Scene<dim>                      &scene,
                 const Parameters                      &prm,
                 const bool                             solves_solid,
                 const DamagePermeabilityCoupling<dim> &coupling);
} // namespace hfpd

#endif
