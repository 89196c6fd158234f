#include <hfpd/errors.h>
#include <hfpd/scene_kinds/scene_kind.h>

namespace hfpd
{
  template <int dim>
  typename SceneKind<dim>::Registry &
  SceneKind<dim>::registry()
  {
    static Registry kinds("scene kind");
    return kinds;
  }

  template <int dim>
  void
  SceneKind<dim>::check(const Scene<dim> &scene, const Parameters &prm) const
  {
    if (needs_solid() && !scene.solid_is_anchored())
      throw InputError(
        "Solid boundary conditions: scene kind '" + prm.scene.kind +
        "' solves a quasi-static solid, which needs at least one side that "
        "is 'fixed', 'roller' or 'displacement' (otherwise its rigid-body "
        "motion is undetermined); all sides are 'free' or 'traction'.");
    if (prm.solid.pore_pressure_force == PorePressureForce::finite_element &&
        !accepts_fe_pore_force())
      throw InputError(
        "entry 'Solid/Pore pressure force' = finite element is "
        "available in 'consolidation' scenes only (scene kind '" +
        prm.scene.kind +
        "'): a Q1 pressure cannot push crack faces apart; use "
        "'peridynamic'.");
    if (prm.fracture.aperture_model == ApertureModel::from_bonds &&
        !needs_solid())
      throw InputError("entry 'Fracture flow/Aperture model' = from bonds "
                       "needs a moving skeleton, but 'Scene/Kind' = " +
                       prm.scene.kind +
                       "; use 'given', or a scene kind with a solid.");
    check_scene(scene);
  }

  template class SceneKind<2>;
  template class SceneKind<3>;
} // namespace hfpd
