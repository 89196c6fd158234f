// @sect3{The hfpd scene driver}
//
// This file is the "step program" of hfpd. A run goes through the same
// stages as a deal.II tutorial: build the mesh from the scene, distribute
// the Q1 degrees of freedom, create the PD nodes on the vertices, map their
// damage to element properties, then march in time and write results.
// What differs between scenes is the physics of one step; that is the
// scene kind's (source/scene_kinds/), chosen by name in 'Scene/Kind'. The
// loop, the recording and the error handling are the same for all and
// live here, once.
//
// Everything that can be wrong with the input is checked in the constructor
// and in setup(), before the output folder is created, so that a bad .prm
// file leaves no half-written results behind.

#include <deal.II/base/utilities.h>

#include <hfpd/coupling/crack_aperture.h>
#include <hfpd/hydraulic_fracture_problem.h>
#include <hfpd/memory_estimate.h>
#include <hfpd/start_warnings.h>
#include <hfpd/stop_request.h>
#include <hfpd/time_grid.h>

#include <csignal>
#include <iomanip>
#include <sstream>
#include <sys/resource.h>

namespace hfpd
{
  double
  peak_memory_over_ranks(const MPI_Comm comm)
  {
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    return Utilities::MPI::sum(usage.ru_maxrss * 1024., comm);
  }

  // @sect4{Construction: the scene, its kind and its check are validated}
  //
  // The kind and the check are found by name in their registries; each
  // checks what it needs of the scene.
  template <int dim>
  HydraulicFractureProblem<dim>::HydraulicFractureProblem(
    const Parameters       &prm,
    const ParameterHandler &prm_handler,
    const MPI_Comm          comm)
    : prm(prm)
    , prm_handler(prm_handler)
    , comm(comm)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    // Each rank times itself (MPI_COMM_SELF); print_wall_time_statistics()
    // gathers min/avg/max over the ranks at the end. A timer on the world
    // communicator would print a warning whenever an input error unwinds.
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    , scene(prm)
    , kind(SceneKind<dim>::registry().create(prm.scene.kind, prm))
    , tria(comm)
    , flow(scene, prm, tria)
    , coupling(prm)
  {
    TimeGrid::check(prm);
    kind->check(scene, prm);
    check_memory(scene, creates_pd_nodes(), comm);
    if (prm.verification.exact_solution != "none")
      check = ExactSolutionCheck<dim>::registry().create(
        prm.verification.exact_solution, scene, prm);
  }

  // @sect4{Set-up: mesh, DoFs, PD nodes and families, element properties}
  //
  // A scene builds only what it needs: without cracks there is no damage,
  // and without a solid to solve no PD nodes are created at all ("model
  // only what a scene requires").
  template <int dim>
  void
  HydraulicFractureProblem<dim>::setup()
  {
    TimerOutput::Scope t(timer, "setup");
    scene.create_mesh(tria);
    flow.attach_timer(timer);
    flow.setup();
    const bool mechanics = kind->needs_solid();
    if (creates_pd_nodes())
      {
        solid = std::make_unique<PeridynamicSolid<dim>>(scene,
                                                        flow.dof_handler(),
                                                        comm);
        solid->setup(mechanics);
        node_damage.reinit(flow.dof_handler().locally_owned_dofs(),
                           flow.locally_relevant_dofs(),
                           comm);
        update_damage_field();
      }
    if (mechanics)
      {
        quasi_static = std::make_unique<QuasiStaticSolver<dim>>(*solid, prm);
        quasi_static->attach_timer(timer);
      }
    fields.reset(new SceneFields<dim>{scene,
                                      prm,
                                      comm,
                                      tria,
                                      flow,
                                      coupling,
                                      solid.get(),
                                      quasi_static.get(),
                                      node_damage,
                                      node_aperture,
                                      timer});
    kind->setup(*fields);
    if (solid && coupling.aperture_from_bonds())
      node_aperture.reinit(flow.dof_handler().locally_owned_dofs(),
                           flow.locally_relevant_dofs(),
                           comm);
    properties_changed =
      coupling.update(flow.dof_handler(),
                      solid ? &node_damage : nullptr,
                      node_aperture.size() ? &node_aperture : nullptr);
    output = std::make_unique<RunOutput<dim>>(*fields);
    if (check)
      check->setup(*fields);
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::creates_pd_nodes() const
  {
    return scene.has_cracks() || kind->needs_solid();
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::update_damage_field()
  {
    TrilinosWrappers::MPI::Vector owned(flow.dof_handler().locally_owned_dofs(),
                                        comm);
    solid->copy_damage_to(owned);
    owned.compress(VectorOperation::insert);
    node_damage = owned;
  }

  // @sect4{Damage and aperture to element properties}
  //
  // Step 3 of the paper's flow chart (Fig. 3): after the solid, the new
  // damage and the crack's aperture (Algorithm 1) give the zones, the
  // permeability (cubic law) and the storage of the next step.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::update_properties(const bool bonds_broke)
  {
    TimerOutput::Scope t(timer, "coupling (damage to properties)");
    if (bonds_broke)
      update_damage_field();
    if (coupling.aperture_from_bonds())
      {
        TrilinosWrappers::MPI::Vector owned(
          flow.dof_handler().locally_owned_dofs(), comm);
        compute_node_apertures(*solid,
                               quasi_static->displacement(),
                               quasi_static->critical_stretch(),
                               owned);
        owned.compress(VectorOperation::insert);
        node_aperture = owned;
      }
    else if (!bonds_broke)
      {
        properties_changed = false;
        return;
      }
    properties_changed =
      coupling.update(flow.dof_handler(),
                      &node_damage,
                      node_aperture.size() ? &node_aperture : nullptr);
  }

  // @sect4{What every step records}
  //
  // The kind's columns are taken once the properties of the step's end are
  // known; then statistics.csv and probes.csv, the sample lines, the
  // exact-solution check and the kind's own history, in that order.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::record(const TimeGrid  &time,
                                        const double     dt,
                                        StepResult<dim> &result)
  {
    result.columns = kind->step_columns(time.current());
    if (scene.grows_zone() && quasi_static)
      {
        result.columns.emplace_back(
          "pd_nodes", double(solid->n_global_peridynamic_nodes()));
        result.columns.emplace_back("pd_nodes_switched",
                                    double(quasi_static->n_switched()));
      }
    output->record_step(time.step_number(), time.current(), dt, result);
    output->record_samples(time);
    if (check)
      check->after_step(time, dt, result, output->verification());
    kind->after_step(time.current(),
                     result,
                     output->balance_error(),
                     time.is_sample_time());
  }

  // @sect4{run(): the one time loop}
  template <int dim>
  void
  HydraulicFractureProblem<dim>::run()
  {
    Timer wall;
    setup();
    auto columns = kind->statistics_columns();
    if (scene.grows_zone() && quasi_static)
      columns.insert(columns.end(), {"pd_nodes", "pd_nodes_switched"});
    output->open(prm_handler, columns, check != nullptr);
    print_banner();
    // Printed in quiet runs too: the tests show what a scene warns of.
    for (const auto &w :
         start_warnings(scene, prm, kind->needs_solid(), coupling))
      pcout << "hfpd: warning: " << w << std::endl;

    TimeGrid time(prm, check ? check->stop_times() : std::vector<double>());
    // Names the step by the time it reaches, as the statistics do.
    const auto at_step = [](const unsigned int step, const double t) {
      std::ostringstream s;
      s << "step " << step << " (t = " << t << " s): ";
      return s.str();
    };
    // The kind's state at t = 0+, if it has one (consolidation: the
    // undrained response), is step 0.
    try
      {
        if (auto initial = kind->initial_step(properties_changed))
          {
            properties_changed = false;
            record(time, 0., *initial);
          }
        else
          output->record_samples(time);
      }
    catch (const NumericalError &e)
      {
        throw NumericalError(at_step(0, time.current()) + e.what());
      }
    output->write_vtu(0.);
    if (!is_quiet())
      kind->print_start(pcout);

    while (!time.is_at_end())
      {
        const double       dt   = time.next_step_size();
        const unsigned int step = time.step_number() + 1;
        StepResult<dim>    result;
        try
          {
            result =
              kind->advance(time.current(), dt, step, properties_changed);
          }
        catch (const NumericalError &e)
          {
            throw NumericalError(at_step(step, time.current() + dt) + e.what());
          }
        time.advance(dt);
        if (kind->updates_properties())
          update_properties(result.bonds_broken > 0);
        else
          properties_changed = false;
        if (result.cascade_capped && !is_quiet())
          pcout << "step " << step << ": the cascade reached 'Solid/Maximum "
                << "cascade rounds' = " << prm.solid.max_cascade_rounds
                << "; bonds beyond s_c remain for the next step" << std::endl;
        record(time, dt, result);
        const bool written = step % prm.output.interval == 0 ||
                             time.is_at_end() || time.is_sample_time() ||
                             kind->must_write(result);
        if (written)
          {
            output->write_vtu(time.current());
            if (!is_quiet())
              kind->print_progress(pcout, step, time.current(), result);
            pcout.get_stream().unsetf(std::ios_base::floatfield);
          }
        if ((stop_signal = StopRequest::received(comm)))
          {
            // The stopped state is written whatever the output interval,
            // so that it can be looked at.
            if (!written)
              output->write_vtu(time.current());
            pcout << "hfpd: stopped by "
                  << (stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
                  << " after step " << step << " (t = " << time.current()
                  << " s of " << time.end() << " s); the summary is of the "
                  << "steps taken" << std::endl;
            break;
          }
      }

    if (check)
      check->print_summary(pcout);
    kind->print_summary(pcout);
    if (quasi_static && quasi_static->has_rigid_plate())
      print_plate_summary(time.current());
    if (scene.grows_zone() && quasi_static)
      pcout << "PD zone: " << quasi_static->n_switched()
            << " finite element vertices became PD nodes; "
            << solid->n_global_peridynamic_nodes() << " PD nodes at the end"
            << std::endl;
    print_timing(wall.wall_time());
  }

  // The plate's equilibrium at the end: a force plate's reaction against
  // its load.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::print_plate_summary(const double t) const
  {
    const double R = quasi_static->plate_reaction();
    pcout << "Rigid plate (" << box_side_names[scene.rigid_plate_side]
          << ") at t = " << t << " s: displacement " << std::scientific
          << std::setprecision(6) << quasi_static->plate_displacement()
          << " m, reaction " << R;
    if (quasi_static->has_force_plate())
      {
        const double P = quasi_static->plate_load(t);
        pcout << ", load " << P << ", |R - P|/|P| = " << std::setprecision(1)
              << std::abs(R - P) / std::max(std::abs(P), 1e-300)
              << (std::abs(R - P) <= 1e-8 * std::abs(P) ? " (equilibrium)" :
                                                          " (NOT balanced)");
      }
    pcout << std::defaultfloat << std::endl;
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::print_banner() const
  {
    if (is_quiet())
      return;
    pcout << "hfpd: " << dim << "D '" << prm.scene.kind << "' scene, "
          << flow.dof_handler().n_dofs() << " pressure DoFs on "
          << Utilities::MPI::n_mpi_processes(comm) << " rank(s)";
    if (solid)
      {
        const auto n_pd = solid->n_global_peridynamic_nodes();
        pcout << ", " << n_pd << " PD nodes";
        if (n_pd < flow.dof_handler().n_dofs())
          pcout << " and " << flow.dof_handler().n_dofs() - n_pd
                << " finite element vertices";
        pcout << " with " << solid->n_global_bonds() << " bonds";
      }
    pcout << "; output in " << output->directory() << "/" << std::endl;
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::print_timing(const double wall_time) const
  {
    if (prm.output.timing)
      {
        timer.print_wall_time_statistics(comm);
        pcout << "Peak memory (sum over ranks): " << std::fixed
              << std::setprecision(1) << peak_memory_over_ranks(comm) / 1048576.
              << " MiB" << std::endl;
        pcout.get_stream().unsetf(std::ios_base::floatfield);
      }
    if (!is_quiet())
      pcout << "Wall time: " << std::setprecision(3) << wall_time << " s"
            << std::endl;
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::is_quiet() const
  {
    return prm.output.screen == ScreenOutput::quiet;
  }

  template class HydraulicFractureProblem<2>;
  template class HydraulicFractureProblem<3>;
} // namespace hfpd
