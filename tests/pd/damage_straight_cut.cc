// Damage of nodes beside a straight cut. For a node at distance h from a
// straight crack, the unweighted damage is the share of its horizon beyond
// the crack: phi = [arccos(2 (h/delta)^2 - 1) - 2 (h/delta) sqrt(1 -
// (h/delta)^2)]/(2 pi) (paper Eq. 1.2_2 with erratum E2). The test checks
// which bonds the crack breaks: from the families it computes the
// unweighted discrete damage sum V_j broken / sum V_j and compares it with
// the formula; it also prints hfpd's Gaussian-weighted damage (Eq. 1.13.4),
// which is smaller because w favours the short bonds that the crack cuts
// less often, and the zone that c1 = 0.2, c2 = 0.35 give each node row.
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <cmath>

#include "../tests.h"

using namespace dealii;

double
geometric_damage(const double h_over_delta)
{
  const double r = h_over_delta;
  if (r >= 1)
    return 0;
  return (std::acos(2 * r * r - 1) - 2 * r * std::sqrt(1 - r * r)) /
         (2 * numbers::PI);
}

void
check(std::ofstream &log, const double m)
{
  const double dx = 0.01;
  // The crack runs along y = 0.255, half a cell above the grid line 0.25.
  const hfpd::Parameters &prm = parameters_from(
    "subsection Geometry\n set Lower left corner = 0, 0\n"
    " set Upper right corner = 1, 0.5\n set Grid spacing dx = 0.01\nend\n"
    "subsection Peridynamics\n set Horizon ratio m = " +
    std::to_string(m) +
    "\nend\nsubsection Cracks\n set Initial cracks = 0, 0.255 : 1, 0.255\n"
    "end\n");
  hfpd::Scene<2>                          scene(prm);
  parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  scene.create_mesh(tria);
  FE_Q<2>       fe(1);
  DoFHandler<2> dofs(tria);
  dofs.distribute_dofs(fe);
  hfpd::PeridynamicSolid<2> solid(scene, dofs, MPI_COMM_WORLD);
  solid.setup();

  log.unsetf(std::ios_base::floatfield);
  log << std::setprecision(6) << "m = " << m << ", delta = " << scene.horizon
      << std::endl
      << "  h/dx  h/delta  formula  unweighted  |diff|  gaussian" << std::endl;
  const auto &bonds = solid.families();
  for (const double h_cells : {0.5, 1.5, 2.5, 3.5, 4.5})
    {
      // The node at x = 0.5 below the crack at distance h.
      const Point<2> target(0.5, 0.255 - h_cells * dx);
      double         values[2] = {0, 0};
      for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
        if (solid.position[i].distance(target) < 1e-9)
          {
            double all = 0, broken = 0;
            for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
              {
                const double v = solid.volume[bonds.neighbour[k]];
                all += v;
                broken += bonds.broken[k] ? v : 0;
              }
            values[0] = broken / all;
            values[1] = solid.damage[i];
          }
      const double unweighted = Utilities::MPI::sum(values[0], MPI_COMM_WORLD);
      const double gaussian   = Utilities::MPI::sum(values[1], MPI_COMM_WORLD);
      const double formula    = geometric_damage(h_cells * dx / scene.horizon);
      log << std::fixed << std::setprecision(4) << "  " << h_cells << "  "
          << h_cells * dx / scene.horizon << "  " << formula << "  "
          << unweighted << "  " << std::abs(unweighted - formula) << "  "
          << gaussian << std::endl;
    }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  check(log, 3);
  check(log, 6);
}
