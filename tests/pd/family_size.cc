// Family sizes at m = 3: 28 neighbours for an interior node in 2D, 122 in
// 3D (all lattice points within the horizon, the node itself excluded).
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>

#include <hfpd/peridynamics/peridynamic_solid.h>

#include "../tests.h"

using namespace dealii;

template <int dim>
void
check(std::ofstream &log)
{
  const std::string       box = dim == 2 ? "0, 0" : "0, 0, 0";
  const std::string       top = dim == 2 ? "1, 1" : "1, 1, 1";
  const hfpd::Parameters &prm = parameters_from(
    "set Dimension = " + std::to_string(dim) +
    "\nsubsection Geometry\n set Lower left corner = " + box +
    "\n set Upper right corner = " + top +
    "\n set Grid spacing dx = " + (dim == 2 ? "0.05" : "0.1") +
    "\nend\nsubsection Peridynamics\n set Horizon ratio m = 3\nend\n");
  hfpd::Scene<dim>                          scene(prm);
  parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
  scene.create_mesh(tria);
  FE_Q<dim>       fe(1);
  DoFHandler<dim> dofs(tria);
  dofs.distribute_dofs(fe);
  hfpd::PeridynamicSolid<dim> solid(scene, dofs, MPI_COMM_WORLD);
  solid.setup();

  // Interior: at least one horizon away from every side.
  unsigned int min_size = 1000000, max_size = 0, n_interior = 0;
  double       volume = 0;
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    {
      volume += solid.volume[i];
      bool interior = true;
      for (unsigned int d = 0; d < dim; ++d)
        interior = interior && solid.position[i][d] >= scene.horizon - 1e-12 &&
                   solid.position[i][d] <= 1 - scene.horizon + 1e-12;
      if (!interior)
        continue;
      ++n_interior;
      min_size = std::min(min_size, solid.families().family_size(i));
      max_size = std::max(max_size, solid.families().family_size(i));
    }
  log << dim << "D, m = 3: interior nodes "
      << Utilities::MPI::sum(n_interior, MPI_COMM_WORLD) << ", family size min "
      << Utilities::MPI::min(min_size, MPI_COMM_WORLD) << " max "
      << Utilities::MPI::max(max_size, MPI_COMM_WORLD) << "; nodes "
      << dofs.n_dofs() << ", bonds " << solid.n_global_bonds()
      << "; sum of node volumes " << Utilities::MPI::sum(volume, MPI_COMM_WORLD)
      << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  check<2>(log);
  check<3>(log);
}
