// step-1: Darcy flow along one crack in a fixed skeleton (paper Ex. 2).
//
// @sect3{Introduction}
//
// This first step builds the smallest complete hfpd computation: Darcy flow
// of the pore fluid through a skeleton that does not move but is cracked.
// It is the paper's Ex. 2 (Sect. 4.2): a long thin specimen with one
// horizontal crack along its whole length, a pressure P0 put suddenly on
// the crack's mouth at x = 0, all edges impermeable elsewhere and the rock
// itself nearly impermeable (k_r = 1e-20 m^2), so that the fluid can only
// go along the crack. The crack then behaves like a one-dimensional
// diffusion problem with diffusivity D = K_w a^2/(12 mu_w) (Eq. 4.4), and
// P/P0 along it is known exactly as a function of x/L and of the
// dimensionless time T_d = D t/L^2 (Eq. 4.3).
//
// What makes it an hfpd computation, and not just a diffusion problem, is
// how the crack gets into the flow. Nobody tells the Darcy solver where the
// crack is. Instead, as in the paper:
// - the peridynamic (PD) nodes sit on the Q1 vertices, and the bonds that
//   cross the crack are broken from the start (doc/theory.md section 2);
// - each node's damage is the weighted share of its broken bonds
//   (Eq. 1.13.4);
// - each element's damage, the mean of its vertices', puts it into the
//   reservoir, transition or fracture zone (thresholds c1, c2; Sect. 2.2),
//   and the zone sets its permeability and storage by Eqs. 2.2.4-2.2.6,
//   the fracture permeability by the cubic law k_f = a^2/12 (Eq. 2.2.8);
// - then the theta scheme of Eq. 3.3.2 advances the pressure.
//
// If you have read deal.II's step-40, the parallel pieces are familiar: a
// p4est triangulation, Trilinos vectors with owned and ghosted entries, and
// a ConditionalOStream that prints on rank 0 only. The step runs unchanged
// with `mpirun -np 2 ./step-1`.
//
// @sect3{Include files}
//
// The hfpd classes this step wires together, in the order data flows
// through them: the scene (box, mesh, crack, boundary conditions), the
// Darcy solver, the PD solid (here only its nodes, bonds and damage), the
// coupling from damage to element properties, a point evaluator for the
// comparison, and the exact solution of Eq. 4.3.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene.h>
#include <hfpd/verification/single_crack_diffusion.h>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace Step1
{
  using namespace dealii;
  using namespace hfpd;

  // @sect3{The <code>CrackDiffusion</code> class}
  //
  // The members are declared in the order they must be built: the scene
  // parses and checks the geometric entries of the .prm file, the
  // triangulation receives its mesh from the scene, DarcyFlow owns the Q1
  // DoFHandler, and the PD solid puts one node on each of that
  // DoFHandler's vertices (a node's global index is its vertex's DoF
  // index, so node fields are Q1 fields; doc/theory.md section 1).
  template <int dim>
  class CrackDiffusion
  {
  public:
    CrackDiffusion(const Parameters &prm);
    void
    run();

  private:
    void
    setup();
    double
    compare_with_exact(const double T_d) const;

    const Parameters                         &prm;
    MPI_Comm                                  comm;
    ConditionalOStream                        pcout;
    Scene<dim>                                scene;
    parallel::distributed::Triangulation<dim> tria;
    DarcyFlow<dim>                            flow;
    PeridynamicSolid<dim>                     solid;
    DamagePermeabilityCoupling<dim>           coupling;
    TrilinosWrappers::MPI::Vector             node_damage;
  };

  template <int dim>
  CrackDiffusion<dim>::CrackDiffusion(const Parameters &prm)
    : prm(prm)
    , comm(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , scene(prm)
    , tria(comm)
    , flow(scene, prm, tria)
    , solid(scene, flow.dof_handler(), comm)
    , coupling(prm)
  {}

  // @sect3{Set-up: from the crack to the element properties}
  //
  // The mesh is uniform with spacing dx; DarcyFlow::setup() distributes the
  // Q1 DoFs and prepares the pressure constraints of the Left side.
  //
  // PeridynamicSolid::setup() then creates the PD nodes, their volumes and
  // bond families (every node within the horizon delta = m dx), breaks the
  // bonds that cross the initial crack and computes the nodal damage. We
  // call it without mechanics: this step never computes a PD force, so the
  // solid needs neither the outer halo of 2 delta nor the families of halo
  // nodes that the forces use.
  //
  // The damage lives on the owned nodes. The coupling reads it as a
  // ghosted Q1 vector, because an element's damage is the mean of all its
  // vertices', some of which another rank may own.
  template <int dim>
  void
  CrackDiffusion<dim>::setup()
  {
    scene.create_mesh(tria);
    flow.setup();
    solid.setup(/*with_mechanics=*/false);

    const IndexSet &owned = flow.dof_handler().locally_owned_dofs();
    TrilinosWrappers::MPI::Vector owned_damage(owned, comm);
    solid.copy_damage_to(owned_damage);
    owned_damage.compress(VectorOperation::insert);
    node_damage.reinit(owned, flow.locally_relevant_dofs(), comm);
    node_damage = owned_damage;

    // Damage -> zone -> k, s, alpha, n for every locally owned element
    // (Eqs. 2.2.4-2.2.6). Counting the zones shows what the crack became: one
    // row of fracture elements that the crack runs through (vertex damage
    // 0.39 > c2) and a transition row on each side (mean damage between c1
    // and c2; doc/theory.md section 3).
    coupling.update(flow.dof_handler(), &node_damage);
    unsigned int n_fracture = 0, n_transition = 0;
    double       k_fracture = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const ElementProperties &p = coupling[cell->active_cell_index()];
          n_fracture += (p.zone == Zone::fracture);
          n_transition += (p.zone == Zone::transition);
          if (p.zone == Zone::fracture)
            k_fracture = p.permeability;
        }
    n_fracture     = Utilities::MPI::sum(n_fracture, comm);
    n_transition   = Utilities::MPI::sum(n_transition, comm);
    k_fracture     = Utilities::MPI::max(k_fracture, comm);
    const double a = coupling.given_aperture();
    pcout << "Mesh: " << tria.n_global_active_cells() << " cells, "
          << flow.dof_handler().n_dofs() << " pressure DoFs = PD nodes, "
          << solid.n_global_bonds() << " bonds" << std::endl
          << "Zones: " << n_fracture << " fracture cells ("
          << n_fracture * scene.dx / scene.initial_cracks[0].length()
          << " x the crack length), " << n_transition
          << " transition cells; k_f/(a^2/12) = " << std::fixed
          << std::setprecision(4) << k_fracture / (a * a / 12.) << std::endl;
  }

  // @sect3{Comparison with the exact solution}
  //
  // P/P0 at n equally spaced points along the crack, x/L = k/n, against
  // Eq. 4.3. The PointEvaluator locates each point once and returns the
  // interpolated Q1 pressure on every rank. We return the largest error
  // |P - P_exact|/P0, the quantity that physics.md section 4 sets targets
  // for.
  template <int dim>
  double
  CrackDiffusion<dim>::compare_with_exact(const double T_d) const
  {
    const LineSegment      &crack = scene.initial_cracks[0];
    const unsigned int      n     = prm.verification.n_points;
    std::vector<Point<dim>> points(n);
    for (unsigned int k = 1; k <= n; ++k)
      for (unsigned int d = 0; d < dim; ++d)
        points[k - 1][d] =
          d < 2 ? crack.a[d] + double(k) / n * (crack.b[d] - crack.a[d]) :
                  0.5 * (scene.lower_left[d] + scene.upper_right[d]);
    const std::vector<double> p =
      PointEvaluator<dim>(flow.dof_handler(), points).evaluate(flow.pressure());

    const double P0    = prm.verification.reference_pressure;
    double       worst = 0;
    for (unsigned int k = 1; k <= n; ++k)
      worst =
        std::max(worst,
                 std::abs(
                   p[k - 1] / P0 -
                   SingleCrackDiffusion::pressure_ratio(double(k) / n, T_d)));
    const unsigned int mid = std::max(1u, n / 2); // nearest x/L = 0.5
    pcout << "  T_d = " << std::setprecision(3) << T_d
          << ": P/P0 at x/L = " << double(mid) / n << " is "
          << std::setprecision(4) << p[mid - 1] / P0 << " (exact "
          << SingleCrackDiffusion::pressure_ratio(double(mid) / n, T_d)
          << "), max |P - P_exact|/P0 = " << worst << std::endl;
    return worst;
  }

  // @sect3{The time loop}
  //
  // The exact solution fixes the times that matter: t_k = T_d,k L^2/D. We
  // march from stop to stop in equal steps no longer than 'Time/Time step',
  // so that the scheme lands on each t_k exactly; DarcyFlow rebuilds its
  // matrix S + theta dt H (and the AMG preconditioner) only when dt or the
  // element properties change, that is at most once per stop here.
  //
  // D comes from the element properties themselves, k_f/(mu_w s_f) with
  // s_f = 1/K_w the storage of a crack full of fluid: the exact solution
  // then describes the crack the coupling actually made.
  //
  // Each DarcyFlow::advance() solves Eq. 3.3.2 once and returns a
  // StepReport; we add up the fluid that entered through the pressure side
  // and the fluid stored, whose difference is what the linear solver left
  // over (doc/theory.md section 4).
  template <int dim>
  void
  CrackDiffusion<dim>::run()
  {
    setup();
    const double a = coupling.given_aperture(), h = scene.dx;
    const double D =
      coupling.fracture_permeability(a, h) /
      (prm.material.fluid_viscosity * coupling.fracture_storage(a, h));
    const double L = scene.initial_cracks[0].length();
    pcout << "D = K_w a^2/(12 mu_w) = " << std::setprecision(2) << D
          << " m^2/s; theta = " << prm.time.theta << std::endl;

    double       time = 0, inflow = 0, stored = 0, worst = 0;
    unsigned int n_steps            = 0;
    bool         properties_changed = true;
    for (const double T_d : prm.verification.dimensionless_times)
      {
        const double stop = T_d * L * L / D;
        const auto   n    = static_cast<unsigned int>(
          std::ceil((stop - time) / prm.time.time_step - 1e-9));
        const double dt = (stop - time) / n;
        for (unsigned int i = 0; i < n; ++i, ++n_steps)
          {
            const auto report =
              flow.advance(time, dt, coupling, properties_changed);
            properties_changed = false;
            time               = (i + 1 == n) ? stop : time + dt;
            inflow += report.injected + report.boundary_inflow;
            stored += report.stored_change;
          }
        worst = std::max(worst, compare_with_exact(T_d));
      }
    pcout << n_steps << " steps; worst max |P - P_exact|/P0 = " << worst
          << " (target <= " << prm.verification.tolerance
          << "): " << (worst <= prm.verification.tolerance ? "met" : "NOT met")
          << std::endl
          << "fluid balance |stored - inflow|/inflow = " << std::scientific
          << std::setprecision(1) << std::abs(stored - inflow) / inflow
          << std::endl;
  }
} // namespace Step1

// @sect3{The main function}
//
// Parameters::read() declares every hfpd entry, reads the file and stops
// with a message naming the entry and the allowed values if anything is
// wrong with it; the Scene constructor then checks the scene itself (the
// crack inside the box, dx dividing the sides). Both throw InputError.
int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      dealii::ParameterHandler                 prm_handler;
      hfpd::Parameters                         prm;
      prm.read(prm_handler, argc > 1 ? argv[1] : "step-1.prm");
      Step1::CrackDiffusion<2> problem(prm);
      problem.run();
    }
  catch (const std::exception &e)
    {
      std::cerr << "step-1: " << e.what() << std::endl;
      return 1;
    }
  return 0;
}

// @sect3{Results}
//
// With step-1.prm (a 1 m x 0.105 m specimen, the paper's fine grid
// dx = 5 mm, delta = 15 mm, Crank-Nicolson, T_d up to 0.5) the program
// prints
//
// clang-format off
//     Mesh: 4200 cells, 4422 pressure DoFs = PD nodes, 115824 bonds
//     Zones: 200 fracture cells (1 x the crack length), 400 transition cells; k_f/(a^2/12) = 1.0000
//     D = K_w a^2/(12 mu_w) = 165.00 m^2/s; theta = 0.50
//       T_d = 0.100: P/P0 at x/L = 0.500 is 0.2651 (exact 0.2643), max |P - P_exact|/P0 = 0.0049
//       T_d = 0.200: P/P0 at x/L = 0.500 is 0.4475 (exact 0.4468), max |P - P_exact|/P0 = 0.0060
//       T_d = 0.300: P/P0 at x/L = 0.500 is 0.5706 (exact 0.5702), max |P - P_exact|/P0 = 0.0023
//       T_d = 0.500: P/P0 at x/L = 0.500 is 0.7381 (exact 0.7378), max |P - P_exact|/P0 = 0.0014
//     100 steps; worst max |P - P_exact|/P0 = 0.0060 (target <= 0.0300): met
//     fluid balance |stored - inflow|/inflow = 1.5e-12
// clang-format on
//
// The zone line shows the crack as the flow sees it: one row of fracture
// elements along the whole crack (200 cells of 5 mm), carrying exactly
// k_f = a^2/12, and a row of transition elements on each side, which carry
// part of the fracture's permeability and storage by Eq. 2.2.6.
//
// Against Eq. 4.3 the largest error over the 20 points and four times is
// 0.006 P0, well inside the 0.03 that physics.md section 4 asks for on
// this grid; at x/L = 0.5 the computed pressure runs about 0.0007 P0 ahead
// of the exact one. On the paper's coarse grid (dx = 10 mm: the box
// 0.11 m high, the crack at y = 0.055) the worst error is 0.0074, so the
// error falls with refinement, as it must. The fluid balance says that the
// fluid stored equals the fluid that came in through the Left side, to
// the linear solver's tolerance. The run takes about 1.5 s on one core;
// `mpirun -np 2 ./step-1` prints the same numbers.
//
// Things to try: theta = 1 (implicit Euler), which damps the start but
// smears the front; 'Fracture flow/Permeability law = cubic law per
// element width', which changes D and therefore the times t_k, but not
// the comparison in T_d; a larger 'Permeability k_r', which lets fluid
// leak off into the rock, so that Eq. 4.3 no longer applies.
