// step-4: a fluid-driven crack, flow and solid staggered (paper Ex. 5).
//
// @sect3{Introduction}
//
// The last of these steps closes the loop of the paper's hydraulic
// fracture model (Sect. 3.4.3 and its flow chart, Fig. 3): fluid injected
// into a closed crack raises the pressure, the pressure opens the crack
// and breaks bonds at its tips, the broken bonds change the damage, the
// damage changes the zones and the opening changes the permeability of
// the crack, and that changes where the next fluid goes. Nothing about the
// crack is prescribed: its pressure, opening and length all come out of
// the computation. The scene is a small version of the paper's Ex. 5
// (case 1): an initial crack in a square of soft, permeable rock, fluid
// injected at the crack's centre, the outer edges fixed and drained.
//
// Compared with step-1 to step-3 there are two new ingredients:
// - the crack aperture comes from the broken bonds (Algorithm 1, Eq. 3.14:
//   the part of a broken bond's relative displacement along the bond),
//   and the cubic law k_f = a^2/12 (Eq. 2.2.8) turns it into the
//   permeability of the fracture elements, step by step;
// - the flow and the solid are solved one after the other within a step,
//   FlowSolidCoupling. The paper's staggered step, one pass of
//   "pressure, then solid", diverges for rock as strongly coupled as
//   Ex. 5's (where diffusion is slow it amplifies a pressure error by
//   about tau = alpha^2/(S K_dr) per step, and tau = 3.6 here), so hfpd
//   iterates the two with the fixed-stress split until the pressure stops
//   changing (doc/theory_fluid_driven.md section 8). The converged step is the
//   implicit coupled step.
//
// Step 3 of the flow chart, from the new displacement to the next step's
// element properties, is not part of FlowSolidCoupling: the
// fields it updates belong to the program, and we write it out below.
//
// @sect3{Include files}
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupled/flow_solid_coupling.h>
#include <hfpd/coupling/crack_aperture.h>
#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/coupling/fracture_zone_cluster.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene.h>
#include <hfpd/verification/sneddon_opening.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

namespace Step4
{
  using namespace dealii;
  using namespace hfpd;

  // @sect3{The <code>FluidDrivenCrack</code> class}
  //
  // The members of step-3, with the staggered scheme instead of the
  // monolithic one, and two ghosted Q1 node fields that the coupling reads:
  // the damage (step-1) and now also the aperture.
  template <int dim>
  class FluidDrivenCrack
  {
  public:
    FluidDrivenCrack(const Parameters &prm);
    void
    run();

  private:
    void
    setup();
    bool
    update_properties(const bool bonds_broke);
    void
    print_state(const double time, const unsigned int bonds_broken);

    const Parameters                         &prm;
    MPI_Comm                                  comm;
    ConditionalOStream                        pcout;
    Scene<dim>                                scene;
    parallel::distributed::Triangulation<dim> tria;
    DarcyFlow<dim>                            flow;
    PeridynamicSolid<dim>                     solid;
    DamagePermeabilityCoupling<dim>           coupling;
    std::unique_ptr<QuasiStaticSolver<dim>>   quasi_static;
    std::unique_ptr<FlowSolidCoupling<dim>>   staggered;
    std::unique_ptr<PointEvaluator<dim>>      injection_point;
    TrilinosWrappers::MPI::Vector             node_damage, node_aperture;
    double p_griffith = 0, initial_length = 0, peak_pressure = 0;
  };

  template <int dim>
  FluidDrivenCrack<dim>::FluidDrivenCrack(const Parameters &prm)
    : prm(prm)
    , comm(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , scene(prm)
    , tria(comm)
    , flow(scene, prm, tria)
    , solid(scene, flow.dof_handler(), comm)
    , coupling(prm)
  {}

  // @sect3{Set-up}
  //
  // As in step-3, plus the staggered scheme and the two node fields. The
  // aperture starts at zero everywhere: the initial crack is closed, so its
  // fracture elements get the law's permeability of a zero aperture, which
  // the coupling raises to the rock's k_r (a closed crack does not seal its
  // element). The first steps therefore push fluid into a crack that barely
  // conducts, and the injection pressure spikes until the crack opens.
  //
  // Printed numbers are made dimensionless with the initial crack: its
  // half length l_0 and Griffith's pressure p_G = sqrt(E' Gc/(pi l_0)), at
  // which it would start to grow under a uniform pressure (Eq. 4.5's
  // Sneddon crack with the energy balance).
  template <int dim>
  void
  FluidDrivenCrack<dim>::setup()
  {
    scene.create_mesh(tria);
    flow.setup();
    solid.setup(/*with_mechanics=*/true);
    quasi_static = std::make_unique<QuasiStaticSolver<dim>>(solid, prm);
    staggered =
      std::make_unique<FlowSolidCoupling<dim>>(flow, *quasi_static, prm);
    injection_point =
      std::make_unique<PointEvaluator<dim>>(flow.dof_handler(),
                                            std::vector<Point<dim>>{
                                              scene.sources.front().location});

    const IndexSet &owned = flow.dof_handler().locally_owned_dofs();
    node_damage.reinit(owned, flow.locally_relevant_dofs(), comm);
    node_aperture.reinit(owned, flow.locally_relevant_dofs(), comm);
    update_properties(/*bonds_broke=*/true);

    initial_length = scene.initial_cracks.front().length();
    p_griffith     = griffith_pressure(prm.material.youngs_modulus,
                                   prm.material.poissons_ratio,
                                   prm.material.fracture_energy,
                                   0.5 * initial_length);
    pcout << flow.dof_handler().n_dofs() << " nodes, " << solid.n_global_bonds()
          << " bonds; s_c = " << std::scientific << std::setprecision(4)
          << quasi_static->critical_stretch() << std::defaultfloat << std::endl;
  }

  // @sect3{From the displacement to the element properties}
  //
  // This is box 3 of the paper's Fig. 3. If bonds broke, the damage changes
  // (Eq. 1.13.4), copied into the ghosted Q1 field as in step-1. The
  // aperture changes every step, because the crack opens and closes with
  // the pressure even where no bond breaks: compute_node_apertures() takes
  // each node's mean a_ij of Eq. 3.14 over its broken bonds. The coupling
  // then recomputes zones and properties (an element's aperture is the mean
  // of its nodes') and says whether anything changed, which tells
  // DarcyFlow whether to rebuild its matrix.
  template <int dim>
  bool
  FluidDrivenCrack<dim>::update_properties(const bool bonds_broke)
  {
    const IndexSet &owned = flow.dof_handler().locally_owned_dofs();
    if (bonds_broke)
      {
        TrilinosWrappers::MPI::Vector damage(owned, comm);
        solid.copy_damage_to(damage);
        damage.compress(VectorOperation::insert);
        node_damage = damage;
      }
    TrilinosWrappers::MPI::Vector aperture(owned, comm);
    compute_node_apertures(solid,
                           quasi_static->displacement(),
                           quasi_static->critical_stretch(),
                           aperture);
    aperture.compress(VectorOperation::insert);
    node_aperture = aperture;
    return coupling.update(flow.dof_handler(), &node_damage, &node_aperture);
  }

  // @sect3{What we print}
  //
  // The injection pressure, read at the injection point from the Q1
  // pressure, and the crack length, measured on the fracture zone: the
  // fracture-zone cells connected to the injection point (FractureZoneCluster),
  // their number times dx. The fracture zone of a straight crack is one
  // element row, but at the initial crack's ends the nodes have only half
  // the damage, so the end cells are transition: the measured length of
  // the initial crack is 2 l_0 - 2 dx.
  template <int dim>
  void
  FluidDrivenCrack<dim>::print_state(const double       time,
                                     const unsigned int bonds_broken)
  {
    const double p = injection_point->evaluate(flow.pressure())[0];
    const auto   crack =
      FractureZoneCluster<dim>::around(scene.sources.front().location,
                                       tria,
                                       coupling,
                                       scene.lower_left,
                                       scene.dx);
    pcout << "  t = " << std::fixed << std::setprecision(3) << time
          << " s: p_inj/p_G = " << std::setprecision(4) << p / p_griffith
          << ", crack length/(2 l_0) = " << crack.length / initial_length
          << ", tips x/l_0 = " << 2 * crack.lower[0] / initial_length << ", "
          << 2 * crack.upper[0] / initial_length << "; bonds broken so far "
          << bonds_broken << std::endl;
  }

  // @sect3{The time loop}
  //
  // Each step: FlowSolidCoupling::advance() (boxes 1 and 2 of
  // Fig. 3: the flow with the skeleton's volume change, the solid under the
  // new pore pressure with bond breaking, iterated to convergence), then
  // the properties for the next step. We track the peak injection pressure
  // (the breakdown of the closed crack) and the fluid balance: the volume
  // injected must equal the volume stored in pores and crack plus the
  // volume the skeleton's deformation made room for, Q^T du (erratum E12:
  // the crack's opening volume enters the fluid's mass balance), less what
  // left through the drained edges.
  template <int dim>
  void
  FluidDrivenCrack<dim>::run()
  {
    setup();
    const double dt = prm.time.time_step;
    const auto   n_steps =
      static_cast<unsigned int>(std::round(prm.time.end_time / dt));
    bool         properties_changed = true;
    unsigned int bonds_broken       = 0;
    double       time = 0, injected = 0, drained = 0, stored = 0;
    double       worst_balance  = 0;
    double       breakdown_time = -1, peak_time = 0;
    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        const auto report =
          staggered->advance(time, dt, coupling, properties_changed, step);
        time = step * dt;
        bonds_broken += report.solid.bonds_broken;
        if (bonds_broken > 0 && breakdown_time < 0)
          breakdown_time = time;
        properties_changed = update_properties(report.solid.bonds_broken > 0);

        injected += report.flow.injected;
        drained += report.flow.boundary_inflow; // negative: outflow
        stored += report.flow.stored_change + report.flow.skeleton_change;
        worst_balance =
          std::max(worst_balance,
                   std::abs(stored - injected - drained) /
                     std::max(std::abs(injected) + std::abs(drained), 1e-300));
        const double p = injection_point->evaluate(flow.pressure())[0];
        if (p > peak_pressure)
          {
            peak_pressure = p;
            peak_time     = time;
          }
        if (step % prm.output.interval == 0 || step == n_steps)
          print_state(time, bonds_broken);
      }
    pcout << "Peak p_inj/p_G = " << std::setprecision(4)
          << peak_pressure / p_griffith << " at t = " << std::setprecision(3)
          << peak_time << " s; first bonds broke at t = " << breakdown_time
          << " s" << std::endl
          << "worst |fluid balance error| = " << std::scientific
          << std::setprecision(1) << worst_balance << std::endl;
  }
} // namespace Step4

// @sect3{The main function}
int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      dealii::ParameterHandler                 prm_handler;
      hfpd::Parameters                         prm;
      prm.read(prm_handler, argc > 1 ? argv[1] : "step-4.prm");
      Step4::FluidDrivenCrack<2> problem(prm);
      problem.run();
    }
  catch (const std::exception &e)
    {
      std::cerr << "step-4: " << e.what() << std::endl;
      return 1;
    }
  return 0;
}

// @sect3{Results}
//
// With step-4.prm (1024 nodes, 40 steps of 2 ms) the program prints
//
// clang-format off
//     1024 nodes, 26404 bonds; s_c = 4.6708e-03
//       t = 0.010 s: p_inj/p_G = 2.0289, crack length/(2 l_0) = 0.9000, tips x/l_0 = -0.9000, 0.9000; bonds broken so far 10
//       t = 0.020 s: p_inj/p_G = 2.5428, crack length/(2 l_0) = 1.1000, tips x/l_0 = -1.1000, 1.1000; bonds broken so far 64
//       t = 0.030 s: p_inj/p_G = 2.4578, crack length/(2 l_0) = 1.7000, tips x/l_0 = -1.7000, 1.7000; bonds broken so far 168
//       t = 0.040 s: p_inj/p_G = 2.6876, crack length/(2 l_0) = 2.1000, tips x/l_0 = -2.1000, 2.1000; bonds broken so far 248
//       t = 0.050 s: p_inj/p_G = 2.9975, crack length/(2 l_0) = 2.5000, tips x/l_0 = -2.5000, 2.5000; bonds broken so far 300
//       t = 0.060 s: p_inj/p_G = 3.0122, crack length/(2 l_0) = 2.7000, tips x/l_0 = -2.7000, 2.7000; bonds broken so far 342
//       t = 0.070 s: p_inj/p_G = 0.5483, crack length/(2 l_0) = 2.9000, tips x/l_0 = -2.9000, 2.9000; bonds broken so far 368
//       t = 0.080 s: p_inj/p_G = 0.5737, crack length/(2 l_0) = 2.9000, tips x/l_0 = -2.9000, 2.9000; bonds broken so far 368
//     Peak p_inj/p_G = 5.6014 at t = 0.002 s; first bonds broke at t = 0.010 s
//     worst |fluid balance error| = 2.7e-06
// clang-format on
//
// The story is the one of the paper's Ex. 5, in miniature. In the first
// step the injected fluid meets a closed crack that hardly conducts: the
// injection pressure spikes to 5.6 p_G. As the crack opens its aperture,
// and with the cubic law its permeability, grow and the pressure drops;
// the first bonds break at t = 0.01 s (breakdown), after which both wings
// grow symmetrically (the tips stay at -x and +x), while the pressure
// slowly rises. At t = 0.07 s the tips reach the last cells before the
// drained edges (at x = 3.1 l_0), the fluid escapes through them, and the
// pressure collapses.
// The fluid balance closes to 3e-6 of the volume injected in every step:
// the fixed-stress iteration converges, and the crack's opening volume is
// accounted for through Q^T du.
//
// These are the numbers of the driver on tests/scenes/fluid_driven_small.prm
// (its output gives them in MPa and metres; p_G = 0.182 MPa here). The
// run takes about 8 s on one core. Things to try: 'Coupling scheme =
// staggered', the paper's single pass, which diverges for this rock
// (doc/theory_fluid_driven.md section 8); a lower injection rate; a second,
// natural crack ('Cracks/Natural cracks') in the way of the growing one (the
// paper's cases 2 and 3).
