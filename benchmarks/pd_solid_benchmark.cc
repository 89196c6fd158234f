// hfpd benchmark: the peridynamic solid (issue 3, item 8). Two modes:
//
//   pd_solid_benchmark forces DIM N        one force evaluation (dilatation
//                                          + internal force) on a box of
//                                          N^DIM nodes, and a STREAM triad
//   pd_solid_benchmark solve SOLVER N [CAP]  a 2D plate of N^2 nodes solved
//                                          with SOLVER ('newton',
//                                          'newton-plain' for plain
//                                          aggregation, or 'adr'); CAP [s] caps
//                                          ADR's iterations
//
// Output is "key = value" lines from rank 0, which benchmarks/pd_solid.sh
// reads. Times are the maximum over the ranks (the slowest rank is what a
// solve waits for).
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>

#include <hfpd/errors.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/osb_force_state.h>
#include <hfpd/peridynamics/osb_tangent_operator.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/peridynamics/sliced_bond_layout.h>
#include <hfpd/scene.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace dealii;

namespace
{
  const MPI_Comm comm = MPI_COMM_WORLD;

  bool
  root()
  {
    return Utilities::MPI::this_mpi_process(comm) == 0;
  }

  double
  max_over_ranks(const double t)
  {
    return Utilities::MPI::max(t, comm);
  }

  /// A field of /proc/self/status in bytes (VmHWM: peak resident set,
  /// VmRSS: current), summed over the ranks.
  double
  status_bytes(const std::string &field)
  {
    std::ifstream in("/proc/self/status");
    double        kib = 0;
    for (std::string line; std::getline(in, line);)
      if (line.rfind(field + ":", 0) == 0)
        kib = std::stod(line.substr(field.size() + 1));
    return Utilities::MPI::sum(1024 * kib, comm);
  }

  /// The bonds of the owned nodes over all ranks (each bond counted once per
  /// end, as PeridynamicSolid::n_global_bonds() counts them).
  template <int dim>
  double
  global_bonds(const hfpd::PeridynamicSolid<dim> &solid)
  {
    return Utilities::MPI::sum<double>(
      solid.families().offsets[solid.n_owned_nodes()], comm);
  }

  /// The bonds that dilatation() visits over all ranks: those of every node
  /// with a family, the halo nodes within delta of an owned node included
  /// (second copies of bonds owned elsewhere). n_global_bonds() counts the
  /// owned families only, so it cannot tell this number; the extra work of
  /// the halo families is paid for in the throughput, which counts owned
  /// bonds only.
  template <int dim>
  double
  global_bonds_with_halo_families(const hfpd::PeridynamicSolid<dim> &solid)
  {
    return Utilities::MPI::sum<double>(
      solid.families().offsets[solid.n_family_nodes()], comm);
  }

  /// The box [0,1]^dim with N nodes per side (dx = 1/(N-1)) and m = 3.
  std::string
  box_prm(const unsigned int dim, const unsigned int n)
  {
    std::ostringstream s;
    s << std::setprecision(17) << "set Dimension = " << dim << "\n"
      << "subsection Geometry\n"
      << " set Lower left corner = " << (dim == 2 ? "0, 0" : "0, 0, 0") << "\n"
      << " set Upper right corner = " << (dim == 2 ? "1, 1" : "1, 1, 1") << "\n"
      << " set Grid spacing dx = " << 1. / (n - 1) << "\n"
      << "end\n"
      << "subsection Peridynamics\n set Horizon ratio m = 3\nend\n";
    return s.str();
  }

  /// The PD scene of tests/pd_setup.h: mesh, Q1 node DoFs, PD nodes with
  /// the mechanics halo (2 delta), built from .prm text.
  template <int dim>
  struct Setup
  {
    explicit Setup(const std::string &text)
      : scene((prm.read_from_string(handler, text), prm))
      , tria(comm)
      , fe(1)
      , dofs(tria)
    {
      scene.create_mesh(tria);
      dofs.distribute_dofs(fe);
      // Created after the mesh: the particle handler attaches to it.
      solid = std::make_unique<hfpd::PeridynamicSolid<dim>>(scene, dofs, comm);
      solid->setup(true);
    }
    ParameterHandler                             handler;
    hfpd::Parameters                             prm;
    hfpd::Scene<dim>                             scene;
    parallel::distributed::Triangulation<dim>    tria;
    FE_Q<dim>                                    fe;
    DoFHandler<dim>                              dofs;
    std::unique_ptr<hfpd::PeridynamicSolid<dim>> solid;
  };

  /// The fastest of 10 matrix-free tangent products K v
  /// (OsbTangentOperator::vmult, what each CG iteration of Newton's solve
  /// costs besides the V-cycle): the two bond loops, the halo exchange of v
  /// and the copies in and out of the Trilinos vectors.
  template <int dim>
  double
  tangent_product_time(hfpd::PeridynamicSolid<dim> &solid,
                       const hfpd::Parameters      &prm)
  {
    const hfpd::QuasiStaticSolver<dim> problem(solid, prm);
    hfpd::OsbTangentOperator<dim>      tangent(problem);
    const IndexSet                     owned =
      hfpd::interleaved_owned(solid.node_dof_handler().locally_owned_dofs(),
                              dim);
    TrilinosWrappers::MPI::Vector src(owned, comm), dst(owned, comm),
      diagonal(owned, comm);
    diagonal = 1.;
    tangent.set_frozen_diagonal(diagonal);
    for (const auto k : owned)
      src[k] = 1e-4 * std::sin(0.37 * k);
    src.compress(VectorOperation::insert);
    double best = 1e300;
    for (unsigned int repeat = 0; repeat < 10; ++repeat)
      {
        MPI_Barrier(comm);
        Timer timer;
        tangent.vmult(dst, src);
        best = std::min(best, max_over_ranks(timer.wall_time()));
      }
    return best;
  }

  template <int dim>
  void
  forces(const unsigned int n)
  {
    Timer        setup_timer;
    Setup<dim>   setup(box_prm(dim, n));
    const double setup_time = max_over_ranks(setup_timer.wall_time());
    const auto  &solid      = *setup.solid;
    hfpd::OsbForceState<dim> osb(solid,
                                 setup.prm.material.youngs_modulus,
                                 setup.prm.material.poissons_ratio);
    // A smooth, non-affine u on every local node: as a function of the
    // position it needs no halo exchange. The loops do the same work for
    // any u; a non-trivial one just gives a meaningful checksum.
    std::vector<double> u(dim * solid.n_local_nodes()), theta, f;
    for (std::size_t i = 0; i < solid.n_local_nodes(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        {
          const auto &x = solid.position[i];
          u[dim * i + d] =
            1e-4 * std::sin(3.1 * x[0] + 1.7 * d) *
              std::cos(2.3 * x[1] + 0.4 * d) +
            (dim == 3 ? 1e-4 * std::sin(1.9 * x[dim - 1] + d) : 0.);
        }

    // The fastest of 10 evaluations; the two halves are timed separately
    // (fastest of each) to show where the time goes.
    double best = 1e300, best_dil = 1e300, best_force = 1e300;
    for (unsigned int repeat = 0; repeat < 10; ++repeat)
      {
        MPI_Barrier(comm);
        Timer timer;
        osb.dilatation(u, theta);
        const double t_dil = timer.wall_time();
        osb.internal_force(u, theta, f);
        const double t_all = timer.wall_time();
        best               = std::min(best, max_over_ranks(t_all));
        best_dil           = std::min(best_dil, max_over_ranks(t_dil));
        best_force = std::min(best_force, max_over_ranks(t_all - t_dil));
      }
    // The halo exchange of u that precedes each evaluation in a solve: not
    // part of the throughput, printed to show what 2 ranks add.
    double best_halo = 1e300;
    for (unsigned int repeat = 0; repeat < 10; ++repeat)
      {
        MPI_Barrier(comm);
        Timer timer;
        solid.halo_exchange().update(u, dim);
        best_halo = std::min(best_halo, max_over_ranks(timer.wall_time()));
      }
    double checksum = 0;
    for (const double v : f)
      checksum += std::abs(v);
    checksum = Utilities::MPI::sum(checksum, comm);

    // STREAM triad in the same process, right after the force loops, so
    // that the bandwidth is that of the machine at the same moment. 2^25
    // doubles per array (256 MiB) per rank defeat every cache.
    const std::size_t   length = std::size_t(1) << 25;
    std::vector<double> a(length, 0.), b(length, 1.), c(length, 2.);
    double              t_triad = 1e300;
    for (unsigned int repeat = 0; repeat < 10; ++repeat)
      {
        // A new scalar each time, so that no repeat can be skipped.
        const double s = 0.5 + repeat;
        MPI_Barrier(comm);
        Timer timer;
        for (std::size_t i = 0; i < length; ++i)
          a[i] = b[i] + s * c[i];
        t_triad = std::min(t_triad, max_over_ranks(timer.wall_time()));
      }
    checksum += a[length / 3]; // keeps the triad from being optimised away

    // The padding of the vectorised loops' layout (the force state builds
    // the same one).
    hfpd::SlicedBondLayout layout;
    layout.reinit(solid.families(), solid.n_owned_nodes());
    const double slots_per_bond =
      Utilities::MPI::sum<double>(layout.neighbour.size(), comm) /
      global_bonds_with_halo_families(solid);

    const double t_tangent = tangent_product_time(*setup.solid, setup.prm);

    const unsigned int ranks     = Utilities::MPI::n_mpi_processes(comm);
    const double       bonds     = global_bonds(solid);
    const double       with_halo = global_bonds_with_halo_families(solid);
    const double       nodes     = solid.node_dof_handler().n_dofs();
    const double       gb_s      = ranks * 24. * length / t_triad / 1e9;
    if (root())
      std::cout << std::setprecision(5) << "dim = " << dim
                << "\nranks = " << ranks
                << "\nthreads per rank = " << MultithreadInfo::n_threads()
                << "\nnodes = " << std::size_t(nodes)
                << "\nbonds = " << std::size_t(bonds)
                << "\nbonds with halo families = " << std::size_t(with_halo)
                << "\nslots per bond = " << slots_per_bond
                << "\nsetup time = " << setup_time << "\nforce time = " << best
                << "\ndilatation time = " << best_dil
                << "\ninternal force time = " << best_force
                << "\nhalo exchange time = " << best_halo
                << "\ntangent product time = " << t_tangent
                << "\nbonds per second = " << bonds / best
                << "\nbonds per second per rank = " << bonds / best / ranks
                << "\ntriad GB/s = " << gb_s
                << "\nbytes per bond at triad bandwidth = "
                << gb_s * 1e9 / (bonds / best) << "\nchecksum = " << checksum
                << std::endl;
  }

  void
  solve(const std::string &solver,
        const std::string &aggregation,
        const unsigned int n,
        const double       cap)
  {
    const std::string text =
      box_prm(2, n) +
      "subsection Material\n set Young's modulus E = 1e9\n"
      " set Poisson's ratio nu = 0.25\nend\n"
      "subsection Solid boundary conditions\n"
      " subsection Left\n  set Type = fixed\n end\n"
      " subsection Right\n  set Type = displacement\n  set Value = 1e-4; 0\n"
      " end\nend\n"
      "subsection Solid\n set Solver = " +
      solver + "\n set Multigrid aggregation = " + aggregation +
      "\n set Critical stretch s_c = 1\n set Residual tolerance = 1e-6\nend\n";
    Timer        setup_timer;
    Setup<2>     setup(text);
    const double setup_time = max_over_ranks(setup_timer.wall_time());
    hfpd::QuasiStaticSolver<2> qs(*setup.solid, setup.prm);
    // The solver's own "solid: ..." sections (tangent assembly, AMG set-up,
    // CG, force evaluation), where the library provides them.
    std::ostringstream null_stream;
    TimerOutput        sections(null_stream,
                         TimerOutput::never,
                         TimerOutput::wall_times);
    qs.attach_timer(sections);

    // ADR's time cap as an iteration cap: one ADR iteration is about one
    // force evaluation (plus vector updates and a halo exchange, hence the
    // 1.2), so the run stops near CAP seconds and still says how far it
    // got, which a killed process could not. (qs.residual() cannot be used
    // here: it reads the external load that only solve() sizes.)
    std::vector<double> theta, f;
    Timer               eval_timer;
    qs.force_state().dilatation(qs.displacement(), theta);
    qs.force_state().internal_force(qs.displacement(), theta, f);
    const double t_eval = max_over_ranks(eval_timer.wall_time());
    if (setup.prm.solid.solver == hfpd::SolidSolver::adr && cap > 0)
      setup.prm.solid.max_adr_iterations =
        std::max(1., std::floor(cap / (1.2 * t_eval)));

    sections.reset(); // only the solve's sections
    const double rss_before = status_bytes("VmRSS");
    MPI_Barrier(comm);
    Timer                              timer;
    hfpd::QuasiStaticSolver<2>::Report report;
    std::string                        status = "converged";
    try
      {
        report = qs.solve_without_breaking(0, 0.);
      }
    catch (const hfpd::NumericalError &e)
      {
        // The message carries |r|/|r_0| and the iteration count reached.
        const std::string message = e.what();
        status                    = "capped";
        const auto at             = message.find("|r|/|r_0| = ");
        if (at != std::string::npos)
          report.residual = std::stod(message.substr(at + 12));
        report.iterations = setup.prm.solid.max_adr_iterations;
        if (root())
          std::cout << "message = " << message << "\n";
      }
    const double wall = max_over_ranks(timer.wall_time());
    // u_x at the node nearest the centre (about 5e-5, the uniform bar's):
    // the two solvers' answers at the same tolerance can be compared.
    const double x_c    = ((n - 1) / 2) * setup.scene.dx;
    double       centre = 0;
    for (std::size_t i = 0; i < setup.solid->n_owned_nodes(); ++i)
      if (setup.solid->position[i].distance(Point<2>(x_c, x_c)) <
          1e-3 * setup.scene.dx)
        centre = qs.displacement()[2 * i];
    centre             = Utilities::MPI::sum(centre, comm);
    const double peak  = status_bytes("VmHWM");
    const double nodes = setup.solid->node_dof_handler().n_dofs();
    const double bonds = global_bonds(*setup.solid); // collective
    if (root())
      std::cout << std::setprecision(5) << "solver = " << solver
                << "\nranks = " << Utilities::MPI::n_mpi_processes(comm)
                << "\nnodes = " << std::size_t(nodes)
                << "\nbonds = " << std::size_t(bonds)
                << "\nsetup time = " << setup_time
                << "\nforce evaluation time = " << t_eval
                << "\nstatus = " << status << "\nsolve time = " << wall
                << "\niterations = " << report.iterations
                << "\nCG iterations = " << report.linear_iterations
                << "\nrelative residual = " << report.residual
                << "\ncentre u_x = " << std::setprecision(8) << centre
                << std::setprecision(5)
                << "\npeak memory MiB = " << peak / 1048576
                << "\npeak memory per node B = " << peak / nodes
                << "\nRSS before solve MiB = " << rss_before / 1048576
                << "\nsolve memory per node B = " << (peak - rss_before) / nodes
                << std::endl;
    for (const auto &[name, time] :
         sections.get_summary_data(TimerOutput::total_wall_time))
      {
        const double t = max_over_ranks(time); // collective: every rank
        if (root())
          std::cout << "section " << name << " = " << t << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  // One thread per rank: the script runs one rank per core, so TBB threads
  // would only compete with the other rank.
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                mode = argc > 1 ? argv[1] : "";
  try
    {
      if (mode == "forces" && argc == 4)
        {
          const unsigned int n = std::stoi(argv[3]);
          if (std::string(argv[2]) == "2")
            forces<2>(n);
          else
            forces<3>(n);
          return 0;
        }
      if (mode == "solve" && (argc == 4 || argc == 5))
        {
          const std::string name   = argv[2];
          const std::string solver = name == "adr" ? "adr" : "newton amg";
          solve(solver,
                name == "newton-plain" ? "plain" : "smoothed",
                std::stoi(argv[3]),
                argc == 5 ? std::stod(argv[4]) : 0);
          return 0;
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "pd_solid_benchmark: " << e.what() << std::endl;
      return 2;
    }
  if (root())
    std::cerr << "Usage: pd_solid_benchmark forces DIM N\n"
                 "       pd_solid_benchmark solve newton|newton-plain|adr N "
                 "[CAP_SECONDS]\n";
  return 1;
}
