// The memory estimate counts the cells that Scene::create_mesh() makes:
// on a uniform mesh, on graded meshes with 2 and 4 coarsening levels, in 2D
// and 3D, the estimate's count against the mesh's; and its PD nodes and
// bytes for the uniform and the hybrid scene (the bytes are a model, good to
// about a factor of 2: doc/user_guide.md).
#include <deal.II/distributed/tria.h>

#include <hfpd/memory_estimate.h>

#include "../tests.h"

template <int dim>
void
compare(std::ofstream &log, const std::string &what, const std::string &text)
{
  const hfpd::Parameters                           &prm = parameters_from(text);
  const hfpd::Scene<dim>                            scene(prm);
  dealii::parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
  scene.create_mesh(tria);
  const hfpd::MemoryEstimate<dim> estimate(scene, true, 1);
  log << what << ": " << tria.n_global_active_cells() << " cells, estimated "
      << estimate.cells << (estimate.truncated ? " (truncated)" : "") << "; "
      << estimate.pd_nodes << " PD nodes of " << estimate.family << " members, "
      << std::setprecision(3) << estimate.bytes / 1048576. << " MiB"
      << std::setprecision(6) << std::endl;
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  const std::string                        box =
    "subsection Geometry\n set Lower left corner = 0, 0\n"
    " set Upper right corner = 1.28, 1.28\n set Grid spacing dx = 0.01\n";
  const std::string zone =
    "subsection Peridynamics\n set PD zone = 0.5, 0.6 : 0.8, 0.7\nend\n";
  compare<2>(log, "2D uniform", box + "end\n");
  compare<2>(log, "2D hybrid, uniform", box + "end\n" + zone);
  compare<2>(log,
             "2D graded, 2 levels",
             box + " set Far-field coarsening levels = 2\nend\n" + zone);
  compare<2>(log,
             "2D graded, 4 levels",
             box + " set Far-field coarsening levels = 4\nend\n" + zone);
  compare<3>(
    log,
    "3D graded, 3 levels",
    "set Dimension = 3\nsubsection Geometry\n"
    " set Lower left corner = 0, 0, 0\n set Upper right corner = 1.6, 1.6, 1.6\n"
    " set Grid spacing dx = 0.05\n set Far-field coarsening levels = 3\nend\n"
    "subsection Peridynamics\n set PD zone = 0.6, 0.6, 0.6 : 1, 1, 1\nend\n");
}
