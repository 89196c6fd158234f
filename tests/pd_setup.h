// hfpd tests: a PD scene from .prm text (mesh, Q1 node DoFs, PD nodes with
// the mechanics halo), shared by the solid tests.
#ifndef hfpd_tests_pd_setup_h
#define hfpd_tests_pd_setup_h

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>

#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/scene.h>

#include "tests.h"

/// .prm text of a square box [0, L]^2 with spacing dx.
inline std::string
square_box(const double L, const double dx)
{
  const std::string l = std::to_string(L);
  return "subsection Geometry\n set Lower left corner = 0, 0\n"
         " set Upper right corner = " +
         l + ", " + l + "\n set Grid spacing dx = " + std::to_string(dx) +
         "\nend\n";
}

/// .prm text of the 0.2 m plate (dx 0.02) with a crack from its right
/// edge to the middle, 0.01 m off the node rows: broken bonds and free
/// crack faces where the dilatation terms reach 2 delta.
inline std::string
cracked_plate()
{
  return square_box(0.2, 0.02) +
         "subsection Cracks\n"
         " set Initial cracks = 0.05, 0.11 : 0.2, 0.11\nend\n";
}

template <int dim>
struct PdSetup
{
  explicit PdSetup(const std::string &prm_text)
    : prm(parameters_from(prm_text))
    , scene(prm)
    , tria(MPI_COMM_WORLD)
    , fe(1)
    , dofs(tria)
  {
    scene.create_mesh(tria);
    dofs.distribute_dofs(fe);
    solid = std::make_unique<hfpd::PeridynamicSolid<dim>>(scene,
                                                          dofs,
                                                          MPI_COMM_WORLD);
    solid->setup(true);
  }

  /// Local index of the owned node at @p p, or -1 if another rank owns it.
  long
  owned_node_at(const dealii::Point<dim> &p) const
  {
    for (std::size_t i = 0; i < solid->n_owned_nodes(); ++i)
      if (solid->position[i].distance(p) < 1e-9)
        return i;
    return -1;
  }

  const hfpd::Parameters                           &prm;
  hfpd::Scene<dim>                                  scene;
  dealii::parallel::distributed::Triangulation<dim> tria;
  dealii::FE_Q<dim>                                 fe;
  dealii::DoFHandler<dim>                           dofs;
  std::unique_ptr<hfpd::PeridynamicSolid<dim>>      solid;
};

#endif
