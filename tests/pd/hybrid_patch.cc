// Patch tests of the hybrid solid (issue 15 point 5): a PD zone in the
// middle of the box, finite element vertices around it, spliced as in
// Zaccariotto et al. 2018 (FiniteElementRows). (1) Under a linear
// displacement every row of the free nodes is zero to round-off (no ghost
// forces), PD and finite element alike, for whole and partial volumes;
// (2) a rigid-body motion gives zero force everywhere; (3) with the linear
// field prescribed on the box's boundary nodes only (the finite element
// rows need no 2 delta layer), Newton with GMRES reproduces it at every
// free node; (4) a uniform pore pressure with the boundary fixed leaves
// u = 0. In 2D and 3D, on uniform meshes and on graded ones (issue 15
// point 2: cells coarsening away from the PD zone, the hanging vertices'
// rows condensed into their parents').
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/hanging_vertices.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include "../pd_uniform_pressure.h"

using namespace dealii;

/// The box [0, L]^dim, the PD zone, the horizon ratio and the far-field
/// coarsening levels of one case.
struct Case
{
  double       L;
  std::string  zone;
  double       m;
  unsigned int levels;
};

template <int dim>
void
check(std::ofstream &log, const std::string &volume_correction, const Case &c)
{
  // The PD nodes lie 2 R (R the family radius) inside the box, so that
  // every family member's family is whole.
  const double      L     = c.L;
  const std::string zone  = c.zone;
  std::string       lower = "0", upper = std::to_string(L);
  for (unsigned int d = 1; d < dim; ++d)
    {
      lower += ", 0";
      upper += ", " + std::to_string(L);
    }
  const std::string u_text = dim == 2 ?
                               "1e-3*x + 4e-4*y; -2e-4*x + 5e-4*y" :
                               "1e-3*x + 4e-4*y; -2e-4*x + 5e-4*y; 3e-4*z";
  const auto        exact  = [](const Point<dim> &x) {
    std::array<double, dim> e;
    e[0] = 1e-3 * x[0] + 4e-4 * x[1];
    e[1] = -2e-4 * x[0] + 5e-4 * x[1];
    if (dim == 3)
      e[dim - 1] = 3e-4 * x[dim - 1];
    return e;
  };
  std::string sides, fixed_sides;
  for (unsigned int s = 0; s < 2 * dim; ++s)
    {
      const std::string side = hfpd::box_side_names[s];
      sides += " subsection " + side +
               "\n  set Type = displacement\n  set Value = " + u_text +
               "\n end\n";
      fixed_sides += " subsection " + side + "\n  set Type = fixed\n end\n";
    }
  const std::string common =
    "set Dimension = " + std::to_string(dim) +
    "\nsubsection Geometry\n set Lower left corner = " + lower +
    "\n set Upper right corner = " + upper +
    "\n set Grid spacing dx = 0.02\n set Far-field coarsening levels = " +
    std::to_string(c.levels) +
    "\nend\n"
    "subsection Material\n set Young's modulus E = 210e9\n"
    " set Poisson's ratio nu = 0.3\nend\n"
    "subsection Solid\n set Residual tolerance = 1e-12\n"
    " set Critical stretch s_c = 1\nend\n"
    "subsection Peridynamics\n set Horizon ratio m = " +
    std::to_string(c.m) + "\n set Volume correction = " + volume_correction +
    "\n set PD zone = " + zone + "\nend\n";
  const std::string name =
    std::to_string(dim) + "D, " + volume_correction +
    (c.levels > 0 ? ", graded (" + std::to_string(c.levels) + " levels)" : "");
  const double force_scale = 210e9 * 1e-3 * std::pow(0.02, dim - 1);
  const auto   report =
    [&](const std::string &what, const double value, const double bound) {
      log << "  " << what << " = " << std::scientific << std::setprecision(0)
          << (value < bound ? 0. : value) << std::defaultfloat
          << (value < bound ? " (round-off: met)" : " (NOT met)") << std::endl;
    };
  {
    PdSetup<dim>                   setup(common);
    const auto                    &solid = *setup.solid;
    const hfpd::OsbForceState<dim> forces(solid, 210e9, 0.3);
    std::size_t                    n_pd = 0, n_fe = 0;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      (solid.peridynamic[i] ? n_pd : n_fe) += 1;
    const hfpd::HangingVertices<dim> hanging(solid);
    log << name << ": " << Utilities::MPI::sum(n_pd, MPI_COMM_WORLD)
        << " PD nodes, " << Utilities::MPI::sum(n_fe, MPI_COMM_WORLD)
        << " finite element vertices (" << hanging.n_global_hanging()
        << " hanging)" << std::endl;
    const auto rows = [&](const auto &field, const bool skip_boundary) {
      std::vector<double> u(dim * solid.n_local_nodes()), theta, f;
      for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
        {
          const auto v = field(solid.position[k]);
          for (unsigned int d = 0; d < dim; ++d)
            u[dim * k + d] = v[d];
        }
      forces.dilatation(u, theta);
      forces.internal_force(u, theta, f);
      hanging.condense(f);
      double worst_pd = 0, worst_fe = 0;
      for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
        {
          bool boundary = false;
          for (unsigned int d = 0; d < dim; ++d)
            boundary = boundary || solid.position[i][d] < 1e-9 ||
                       solid.position[i][d] > L - 1e-9;
          if (boundary && skip_boundary)
            continue;
          for (unsigned int d = 0; d < dim; ++d)
            (solid.peridynamic[i] ? worst_pd : worst_fe) =
              std::max(solid.peridynamic[i] ? worst_pd : worst_fe,
                       std::abs(f[dim * i + d]) / force_scale);
        }
      return std::make_pair(Utilities::MPI::max(worst_pd, MPI_COMM_WORLD),
                            Utilities::MPI::max(worst_fe, MPI_COMM_WORLD));
    };
    const auto linear = rows(exact, true);
    report("linear field, max |F|/(E 1e-3 dx^" + std::to_string(dim - 1) +
             ") over the PD rows",
           linear.first,
           1e-9);
    report("  over the finite element rows off the boundary",
           linear.second,
           1e-9);
    const auto rigid = rows(
      [](const Point<dim> &x) {
        std::array<double, dim> e;
        e[0] = 1e-3 - 1e-4 * x[1];
        e[1] = -2e-3 + 1e-4 * x[0];
        if (dim == 3)
          e[dim - 1] = 5e-4;
        return e;
      },
      false);
    report("rigid-body motion, max |F| over all rows",
           std::max(rigid.first, rigid.second),
           1e-9);
  }
  {
    PdSetup<dim> setup(common + "subsection Solid boundary conditions\n" +
                       sides + "end\n");
    auto        &solid = *setup.solid;
    hfpd::QuasiStaticSolver<dim> qs(solid, setup.prm);
    const auto                   result = qs.solve_without_breaking(0, 0.);
    double                       worst  = 0;
    const auto                  &u      = qs.displacement();
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        const auto e = exact(solid.position[i]);
        for (unsigned int d = 0; d < dim; ++d)
          worst = std::max(worst, std::abs(u[dim * i + d] - e[d]));
      }
    worst = Utilities::MPI::max(worst, MPI_COMM_WORLD);
    report("linear field on the boundary nodes, Newton-GMRES (" +
             std::string(result.residual <= 1e-12 ? "converged" :
                                                    "NOT converged") +
             "), max |u - u_exact|/(1e-3 L)",
           worst / (1e-3 * L),
           1e-9);
  }
  {
    PdSetup<dim> setup(common + "subsection Solid boundary conditions\n" +
                       fixed_sides + "end\n");
    const double worst = max_displacement_under_uniform_pressure(setup, 1e7);
    report("uniform alpha p = 10 MPa, boundary fixed, max |u|/(p L/E)",
           worst / (1e7 * L / 210e9),
           1e-9);
  }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  const Case                       plane{0.48, "0.16, 0.16 : 0.32, 0.34", 3, 0};
  const Case graded_plane{0.96, "0.40, 0.40 : 0.56, 0.58", 3, 2};
  check<2>(log, "none", plane);
  check<2>(log, "partial volume", plane);
  check<2>(log, "partial volume", graded_plane);
  check<3>(log, "none", {0.4, "0.14, 0.14, 0.14 : 0.26, 0.26, 0.26", 3, 0});
  check<3>(log, "none", {0.64, "0.24, 0.24, 0.24 : 0.40, 0.40, 0.40", 2, 2});
}
