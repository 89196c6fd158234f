// hfpd tests: a 2D flow-only set-up without cracks (scene, mesh, Darcy
// solver and element properties), for tests that drive DarcyFlow directly.
#ifndef hfpd_tests_flow_setup_h
#define hfpd_tests_flow_setup_h

#include <deal.II/distributed/tria.h>

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>

struct FlowSetup
{
  explicit FlowSetup(const hfpd::Parameters &parameters)
    : prm(parameters)
    , scene(prm)
    , tria(MPI_COMM_WORLD)
    , flow(scene, prm, tria)
    , coupling(prm)
  {
    scene.create_mesh(tria);
    flow.setup();
    coupling.update(flow.dof_handler(), nullptr);
  }

  const hfpd::Parameters                         &prm;
  hfpd::Scene<2>                                  scene;
  dealii::parallel::distributed::Triangulation<2> tria;
  hfpd::DarcyFlow<2>                              flow;
  hfpd::DamagePermeabilityCoupling<2>             coupling;
};

#endif
