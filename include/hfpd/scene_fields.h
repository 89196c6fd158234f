// hfpd: what the driver owns and hands to the scene kinds, the
// exact-solution checks and the output: the scene, the parameters, the
// mesh, the flow, the damage-to-permeability coupling and, where the scene
// has them, the PD nodes and the quasi-static solid.
#ifndef hfpd_scene_fields_h
#define hfpd_scene_fields_h

#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/scene.h>

#include <functional>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  struct SceneFields
  {
    const Scene<dim>                                &scene;
    const Parameters                                &prm;
    MPI_Comm                                         comm;
    const parallel::distributed::Triangulation<dim> &tria;
    DarcyFlow<dim>                                  &flow;
    const DamagePermeabilityCoupling<dim>           &coupling;
    /// Null where the scene has no PD nodes (no cracks, no solid).
    PeridynamicSolid<dim> *solid;
    /// Null where the scene solves no solid ('flow only').
    QuasiStaticSolver<dim> *quasi_static;
    /// Node damage and aperture as ghosted Q1 fields (size 0 if the scene
    /// has none).
    const TrilinosWrappers::MPI::Vector &node_damage;
    const TrilinosWrappers::MPI::Vector &node_aperture;
    TimerOutput                         &timer;

    /// Component @p d of the solid's displacement as a ghosted Q1 field
    /// (the nodes' DoF indices are the scalar Q1 ones).
    TrilinosWrappers::MPI::Vector
    displacement_component(const unsigned int d) const;

    /// 1 at the PD nodes, 0 at the finite element vertices of a hybrid
    /// solid, as a ghosted Q1 field.
    TrilinosWrappers::MPI::Vector
    peridynamic_nodes() const;

  private:
    /// @p value_of(i) at each owned PD node i, as a ghosted Q1 field.
    TrilinosWrappers::MPI::Vector
    node_field(const std::function<double(std::size_t)> &value_of) const;
  };
} // namespace hfpd

#endif
