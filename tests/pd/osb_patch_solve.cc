// Patch tests through the quasi-static solvers (physics.md section 2):
// (1) a linear displacement field imposed on a boundary layer 2 delta
// thick is reproduced by the free interior nodes to round-off; (2) a
// uniform pore pressure with the same layer fixed leaves u = 0 to
// round-off. In 2D with Newton-AMG and with ADR, and in 3D with Newton;
// in 2D with partial volumes too, whose families reach R = delta +
// sqrt(2) dx/2, so that the layer must be 2 R thick.
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/quasi_static_solver.h>

#include "../pd_uniform_pressure.h"

using namespace dealii;

template <int dim>
void
check(std::ofstream     &log,
      const std::string &solver,
      const std::string &volume_correction = "none")
{
  // 3D is smaller: its tangent couples about 900 nodes per row.
  const double      L     = dim == 2 ? 0.4 : 0.32;
  const std::string upper = dim == 2 ? "0.4, 0.4" : "0.32, 0.32, 0.32";
  const std::string lower = dim == 2 ? "0, 0" : "0, 0, 0";
  // u = (1e-3 x + 4e-4 y, -2e-4 x + 5e-4 y[, 3e-4 z]).
  const std::string u_exact = dim == 2 ?
                                "1e-3*x + 4e-4*y; -2e-4*x + 5e-4*y" :
                                "1e-3*x + 4e-4*y; -2e-4*x + 5e-4*y; 3e-4*z";
  std::string       sides, fixed_sides;
  for (const char *side : {"Left", "Right", "Bottom", "Top", "Front", "Back"})
    {
      if (dim == 2 &&
          (std::string(side) == "Front" || std::string(side) == "Back"))
        continue;
      sides += std::string(" subsection ") + side +
               "\n  set Type = displacement\n  set Value = " + u_exact +
               "\n end\n";
      fixed_sides +=
        std::string(" subsection ") + side + "\n  set Type = fixed\n end\n";
    }
  const std::string common =
    "set Dimension = " + std::to_string(dim) +
    "\n"
    "subsection Geometry\n set Lower left corner = " +
    lower + "\n set Upper right corner = " + upper +
    "\n set Grid spacing dx = 0.02\nend\n"
    "subsection Material\n set Young's modulus E = 210e9\n"
    " set Poisson's ratio nu = 0.3\nend\n"
    "subsection Solid\n set Solver = " +
    solver +
    "\n set Residual tolerance = 1e-12\n set Critical stretch s_c = 1\nend\n"
    "subsection Peridynamics\n set Volume correction = " +
    volume_correction + "\nend\n";
  const hfpd::Parameters &common_prm = parameters_from(common);
  const bool              partial = common_prm.peridynamics.volume_correction ==
                       hfpd::VolumeCorrection::partial_volume;
  // The layer that makes the interior exact is twice the family radius.
  const double      radius = hfpd::Scene<dim>(common_prm).family_radius;
  const std::string name   = solver + (partial ? ", partial volume" : "");
  const std::string layer  = partial ? "2 R" : "2 delta";
  {
    PdSetup<dim>                 setup(common +
                       "subsection Solid boundary conditions\n"
                                       " set Layer thickness = " +
                       std::to_string(2 * radius) + "\n" + sides + "end\n");
    auto                        &solid = *setup.solid;
    hfpd::QuasiStaticSolver<dim> qs(solid, setup.prm);
    const auto                   report = qs.solve_without_breaking(0, 0.);
    double                       worst = 0, n_free = 0;
    const auto                  &u = qs.displacement();
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        const Point<dim> &x    = solid.position[i];
        double            e[3] = {1e-3 * x[0] + 4e-4 * x[1],
                                  -2e-4 * x[0] + 5e-4 * x[1],
                       dim == 3 ? 3e-4 * x[dim - 1] : 0.};
        bool              free = true;
        for (unsigned int d = 0; d < dim; ++d)
          free = free && !qs.frozen()[dim * i + d];
        if (!free)
          continue;
        ++n_free;
        for (unsigned int d = 0; d < dim; ++d)
          worst = std::max(worst, std::abs(u[dim * i + d] - e[d]));
      }
    worst            = Utilities::MPI::max(worst, MPI_COMM_WORLD);
    n_free           = Utilities::MPI::sum(n_free, MPI_COMM_WORLD);
    const double rel = worst / (1e-3 * L);
    log << std::defaultfloat << std::setprecision(6) << dim << "D " << name
        << ": linear field on a " << layer << " layer, " << n_free
        << " free nodes, max |u - u_exact|/(1e-3 L) = " << std::scientific
        << std::setprecision(0) << (rel < 1e-9 ? 0. : rel) << std::defaultfloat
        << (rel < 1e-9 ? " (round-off: met)" : " (NOT met)")
        << ", converged: " << (report.residual <= 1e-12 ? "yes" : "no")
        << std::endl;
  }
  {
    PdSetup<dim> setup(common +
                       "subsection Solid boundary conditions\n"
                       " set Layer thickness = " +
                       std::to_string(2 * radius) + "\n" + fixed_sides +
                       "end\n");
    const double worst = max_displacement_under_uniform_pressure(setup, 1e7);
    // Scale: the displacement p L/E that an unconfined body would see.
    const double rel = worst / (1e7 * L / 210e9);
    log << dim << "D " << name << ": uniform alpha p = 10 MPa, " << layer
        << " layer fixed: max |u|/(p L/E) = " << std::scientific
        << std::setprecision(0) << (rel < 1e-9 ? 0. : rel) << std::defaultfloat
        << (rel < 1e-9 ? " (round-off: met)" : " (NOT met)") << std::endl;
  }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  check<2>(log, "newton amg");
  check<2>(log, "adr");
  check<2>(log, "newton amg", "partial volume");
  check<3>(log, "newton amg");
}
