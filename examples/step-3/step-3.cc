// step-3: consolidation, flow and solid in one system (paper Ex. 1).
//
// @sect3{Introduction}
//
// step-1 moved fluid through a skeleton that did not move; step-2 moved a
// skeleton under a pressure that did not flow. This step couples the two
// both ways: the paper's Ex. 1 (Sect. 4.1), the consolidation of a
// saturated column. A column of length L is loaded suddenly by a
// compressive traction P0 on its top face x = 0, where it also drains
// (p = 0); its bottom x = L is fixed and impermeable, its sides are
// rollers and impermeable. At t = 0+ the fluid has had no time to leave,
// so it carries most of the load: p = v P0 inside (the undrained
// response). Then the fluid escapes through the top, the pressure falls
// and the column settles; Eqs. 4.1-4.2 give p(x, t) and u(x, t) exactly
// (with errata E6 and E7).
//
// Two terms couple the fields (doc/theory.md section 7):
// - the pore pressure pushes on the skeleton, the force -Q p in the solid's
//   equation (here the finite element form Q p, 'Solid/Pore pressure force
//   = finite element', which makes the system symmetric);
// - the skeleton's volume change makes room for fluid, the term
//   Q^T (u^{n+1} - u^n) in the fluid's mass balance, Q the FE coupling
//   matrix of Eq. 3.1.2.
//
// The fluid equation alone is stiff against the solid's here (a strongly
// coupled problem), so hfpd solves both in one system per step, the
// monolithic u-p scheme of Sect. 3.4.1 (Eq. 3.2.2):
//
//     [ K     -Q              ] [du]   [ r_u ]
//     [ Q^T    S + theta dt H ] [dp] = [ r_p ],
//
// K the linearised OSB tangent of the PD solid, factorised by MUMPS.
// MonolithicCoupledStep assembles and solves it; this step shows how the
// pieces it needs are made, and drives it.
//
// @sect3{Include files}
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <hfpd/coupled/monolithic_coupled_step.h>
#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene.h>
#include <hfpd/verification/one_dimensional_consolidation.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

namespace Step3
{
  using namespace dealii;
  using namespace hfpd;

  // @sect3{The <code>Consolidation</code> class}
  //
  // The same members as in step-1, plus the solid's equilibrium solver and
  // the coupled scheme. Both take references to objects that must be set
  // up first (the solid's families, the flow's DoFs), hence the pointers.
  // The exact solution is an object too: it reads the material and the
  // column's length from the parameters and the scene.
  template <int dim>
  class Consolidation
  {
  public:
    Consolidation(const Parameters &prm);
    void
    run();

  private:
    void
    setup();
    double
    compare_with_exact(const double time) const;

    const Parameters                           &prm;
    MPI_Comm                                    comm;
    ConditionalOStream                          pcout;
    Scene<dim>                                  scene;
    parallel::distributed::Triangulation<dim>   tria;
    DarcyFlow<dim>                              flow;
    PeridynamicSolid<dim>                       solid;
    DamagePermeabilityCoupling<dim>             coupling;
    std::unique_ptr<QuasiStaticSolver<dim>>     quasi_static;
    std::unique_ptr<MonolithicCoupledStep<dim>> consolidation;
    OneDimensionalConsolidation<dim>            exact;
  };

  template <int dim>
  Consolidation<dim>::Consolidation(const Parameters &prm)
    : prm(prm)
    , comm(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , scene(prm)
    , tria(comm)
    , flow(scene, prm, tria)
    , solid(scene, flow.dof_handler(), comm)
    , coupling(prm)
    , exact(scene, prm)
  {}

  // @sect3{Set-up}
  //
  // The column has no crack, so every element is reservoir rock and
  // DamagePermeabilityCoupling::update() needs no damage field (a null
  // pointer means zero damage). It still has to run: it is what gives each
  // element its permeability k_r, storage s_r and Biot coefficient alpha,
  // which both the flow matrices S, H and the coupling matrix Q use.
  //
  // The solid is set up with mechanics (see step-2), and the
  // QuasiStaticSolver reads the traction on the top and the rollers and
  // the fixed bottom from the scene. MonolithicCoupledStep borrows the
  // flow and the solid: it asks DarcyFlow for S + theta dt H and its
  // right-hand side, the solid for its residual and tangent, and assembles
  // Q itself.
  template <int dim>
  void
  Consolidation<dim>::setup()
  {
    scene.create_mesh(tria);
    flow.setup();
    solid.setup(/*with_mechanics=*/true);
    coupling.update(flow.dof_handler(), nullptr);
    quasi_static = std::make_unique<QuasiStaticSolver<dim>>(solid, prm);
    consolidation =
      std::make_unique<MonolithicCoupledStep<dim>>(flow, *quasi_static, prm);
    pcout << "Column L = " << exact.column_length() << " m, "
          << flow.dof_handler().n_dofs() << " nodes, " << solid.n_global_bonds()
          << " bonds; v = " << std::setprecision(5)
          << exact.undrained_pressure_ratio()
          << ", c = " << exact.consolidation_coefficient() << " m^2/s"
          << std::endl;
  }

  // @sect3{Comparison with the exact solution}
  //
  // p/P0 on the column's axis at x/L = 0.1, 0.25, 0.5, 0.75 and 1 (the
  // points of OneDimensionalConsolidation), and the settlement of the top,
  // u(0, t)/(a P0 L) with a = 1/(lambda + 2 mu) the constrained
  // compressibility. The top's axis point is a PD node: its owner reads
  // u_x there, and a sum over the ranks gives it to all. We print the top
  // settlement against the exact one and return the largest pressure
  // error.
  template <int dim>
  double
  Consolidation<dim>::compare_with_exact(const double time) const
  {
    const double P0 = prm.verification.reference_pressure;
    const auto   p =
      PointEvaluator<dim>(flow.dof_handler(), exact.pressure_points())
        .evaluate(flow.pressure());
    double worst = 0;
    for (unsigned int k = 0; k < p.size(); ++k)
      worst =
        std::max(worst,
                 std::abs(p[k] / P0 -
                          exact.pressure_ratio(exact.pressure_points()[k][0] -
                                                 scene.lower_left[0],
                                               time)));

    const Point<dim> &top   = exact.displacement_points()[0];
    double            u_top = 0;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      if (solid.position[i].distance(top) < 1e-6 * scene.dx)
        u_top = quasi_static->displacement()[dim * i];
    u_top = Utilities::MPI::sum(u_top, comm) /
            (exact.constrained_compressibility() * P0 * exact.column_length());
    const double u_exact = exact.settlement_ratio(0., time);

    pcout << "  t = " << std::fixed << std::setprecision(1) << std::setw(5)
          << time << " s: max |p/P0 - exact| = " << std::setprecision(4)
          << worst << ", top settlement u/(a P0 L) = " << u_top << " (exact "
          << u_exact << ", rel. error " << std::abs(u_top / u_exact - 1) << ")"
          << std::endl;
    return worst;
  }

  // @sect3{The time loop}
  //
  // The first call, with dt = 0, is the undrained response: in the fluid
  // row S + theta dt H becomes S, so no fluid moves and the load is shared
  // between skeleton and fluid as v says. From that equilibrium the theta
  // scheme starts (theta = 1: Crank-Nicolson would oscillate after the
  // sudden load; physics.md section 4).
  //
  // As in step-1 we march from check time to check time in equal steps.
  // The element properties never change (no bond breaks in this scene), so
  // properties_changed is true only for the first call; MUMPS keeps its
  // factorisation as long as dt stays the same.
  template <int dim>
  void
  Consolidation<dim>::run()
  {
    setup();
    double       time = 0, worst = 0;
    unsigned int step = 0;
    consolidation->advance(time, 0., coupling, true, step);
    pcout << "Undrained state (t = 0+) and the drained consolidation:"
          << std::endl;
    compare_with_exact(time);
    for (const double stop : prm.verification.check_times)
      {
        if (stop <= time)
          continue;
        const auto n = static_cast<unsigned int>(
          std::ceil((stop - time) / prm.time.time_step - 1e-9));
        const double dt = (stop - time) / n;
        for (unsigned int i = 0; i < n; ++i)
          {
            consolidation->advance(time, dt, coupling, false, ++step);
            time = (i + 1 == n) ? stop : time + dt;
          }
        worst = std::max(worst, compare_with_exact(time));
      }
    pcout << step
          << " steps; worst |p/P0 - exact| for t > 0 = " << std::setprecision(4)
          << worst << " (target <= " << prm.verification.tolerance
          << "): " << (worst <= prm.verification.tolerance ? "met" : "NOT met")
          << std::endl;
  }
} // namespace Step3

// @sect3{The main function}
int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      dealii::ParameterHandler                 prm_handler;
      hfpd::Parameters                         prm;
      prm.read(prm_handler, argc > 1 ? argv[1] : "step-3.prm");
      Step3::Consolidation<2> problem(prm);
      problem.run();
    }
  catch (const std::exception &e)
    {
      std::cerr << "step-3: " << e.what() << std::endl;
      return 1;
    }
  return 0;
}

// @sect3{Results}
//
// With step-3.prm (the paper's grid, 4221 nodes, dt = 1 s, 100 steps) the
// program prints
//
// clang-format off
//     Column L = 10 m, 4221 nodes, 110232 bonds; v = 1.8762, c = 0.37523 m^2/s
//     Undrained state (t = 0+) and the drained consolidation:
//       t =   0.0 s: max |p/P0 - exact| = 0.0870, top settlement u/(a P0 L) = 0.0667 (exact 0.0619, rel. error 0.0766)
//       t =  20.0 s: max |p/P0 - exact| = 0.0142, top settlement u/(a P0 L) = 0.3520 (exact 0.3519, rel. error 0.0003)
//       t =  40.0 s: max |p/P0 - exact| = 0.0174, top settlement u/(a P0 L) = 0.4699 (exact 0.4719, rel. error 0.0043)
//       t =  60.0 s: max |p/P0 - exact| = 0.0186, top settlement u/(a P0 L) = 0.5592 (exact 0.5631, rel. error 0.0070)
//       t =  80.0 s: max |p/P0 - exact| = 0.0188, top settlement u/(a P0 L) = 0.6315 (exact 0.6374, rel. error 0.0092)
//       t = 100.0 s: max |p/P0 - exact| = 0.0184, top settlement u/(a P0 L) = 0.6911 (exact 0.6987, rel. error 0.0109)
//     100 steps; worst |p/P0 - exact| for t > 0 = 0.0188 (target <= 0.0300): met
// clang-format on
//
// These are the numbers of the driver on prm/consolidation_1d.prm
// (doc/verification.md, Ex. 1): both targets of physics.md section 4 are
// met, the pressure within 0.019 P0 for t >= 20 s and the top settlement
// within 1.1 %. At t = 0+ the largest pressure error, 0.087, is at
// x = 0.1 L next to the drained face, where the exact undrained pressure
// jumps from 0 to v P0 and the Q1 pressure cannot. It was 0.11 without the
// pressure stabilisation that the consolidation kind switches on by
// default ('Flow/Pressure stabilisation', doc/theory.md section 7), which
// also makes the undrained pressure flat inside; its price is the
// undrained settlement, 7.7 % off at t = 0+ (1.0 % without), while from
// 20 s on the two agree to 1e-4. The settlement's error
// grows slowly with time; it comes from the PD skeleton near the loaded
// face, whose families are cut by the boundary (physics.md section 2,
// surface effect).
//
// The run takes a few seconds on one core; MUMPS' two factorisations
// (dt = 0 and dt = 1 s) and the 100 solves with them take about 1 s of it
// (doc/verification.md, Ex. 1).
// Things to try: theta = 0.5, which oscillates after the sudden load (the
// error at t = 20 s grows to about 0.1); 'Solid/Pore pressure force =
// peridynamic', the paper's form, which makes the system unsymmetric
// (MUMPS then factorises it as LU) and less accurate near the boundaries.
