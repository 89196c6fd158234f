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
#include <hfpd/coupling/crack_cut_cells.h>
#include <hfpd/hydraulic_fracture_problem.h>
#include <hfpd/memory_estimate.h>
#include <hfpd/peridynamics/peridynamic_zone_growth.h>
#include <hfpd/start_warnings.h>
#include <hfpd/stop_request.h>
#include <hfpd/time_grid.h>

#include <csignal>
#include <filesystem>
#include <iomanip>
#include <set>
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
    const MPI_Comm          comm,
    TimerOutput            &timer,
    const Timer            &wall,
    const RunStart          start,
    const double            repeat_step)
    : prm(prm)
    , prm_handler(prm_handler)
    , comm(comm)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , timer(timer)
    , wall(wall)
    , start(start)
    , step_control(prm)
    , repeat(repeat_step)
    , parameter_entries(Parameters::entries(prm_handler))
    , checkpoint_interval(
        CheckpointInterval::parse(prm.output.checkpoint_interval))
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
    // A run that refined ahead of its zone goes on on the refined mesh.
    if (start != RunStart::fresh && scene.zone_growth_remeshing &&
        Utilities::MPI::broadcast(comm,
                                  std::filesystem::exists(start_path()),
                                  0))
      scene.extend_growth_region(
        Checkpoint<dim>::stored_boxes(start_path(),
                                      "scene/growth region extensions"));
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
        if (coupling.counts_cut_cells())
          node_cut_masks.reinit(flow.dof_handler().locally_owned_dofs(),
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
    coupling.set_holes(scene.holes);
    properties_changed =
      coupling.update(flow.dof_handler(),
                      solid ? &node_damage : nullptr,
                      node_aperture.size() ? &node_aperture : nullptr,
                      node_cut_masks.size() ? &node_cut_masks : nullptr);
    output = std::make_unique<RunOutput<dim>>(*fields);
    if (check)
      check->setup(*fields);
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::creates_pd_nodes() const
  {
    return scene.has_cut_bonds() || kind->needs_solid();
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
    if (node_cut_masks.size())
      {
        owned = 0;
        compute_broken_neighbour_masks(*solid, scene.dx, owned);
        owned.compress(VectorOperation::insert);
        node_cut_masks = owned;
      }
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
                      node_aperture.size() ? &node_aperture : nullptr,
                      node_cut_masks.size() ? &node_cut_masks : nullptr);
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
    if (step_control.is_on())
      {
        result.columns.emplace_back("step_error", step_control.last_error());
        result.columns.emplace_back("rejected_steps",
                                    double(step_control.rejections()));
      }
    if (scene.grows_zone() && quasi_static)
      {
        result.columns.emplace_back(
          "pd_nodes", double(solid->n_global_peridynamic_nodes()));
        result.columns.emplace_back("pd_nodes_switched",
                                    double(quasi_static->n_switched()));
        if (scene.zone_growth_remeshing)
          result.columns.emplace_back("vertices",
                                      double(flow.dof_handler().n_dofs()));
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
  RunEnd
  HydraulicFractureProblem<dim>::run()
  {
    setup();
    TimeGrid   time(prm, check ? check->stop_times() : std::vector<double>());
    const bool resumed =
      start != RunStart::fresh && resume_from_checkpoint(time);
    if (resumed && start == RunStart::rollback)
      step_control.repeat_with(repeat);
    auto columns = kind->statistics_columns();
    if (step_control.is_on())
      columns.insert(columns.end(), {"step_error", "rejected_steps"});
    if (scene.grows_zone() && quasi_static)
      {
        columns.insert(columns.end(), {"pd_nodes", "pd_nodes_switched"});
        if (scene.zone_growth_remeshing)
          columns.push_back("vertices");
      }
    output->open(prm_handler, columns, check != nullptr);
    // A checkpoint of an earlier run must not be resumed with this run's
    // files.
    if (!resumed && Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::remove(checkpoint_path());
    const bool prints_start =
      start == RunStart::fresh || start == RunStart::resume;
    if (prints_start)
      {
        print_banner();
        // Printed in quiet runs too: the tests show what a scene warns of.
        for (const auto &w :
             start_warnings(scene, prm, kind->needs_solid(), coupling))
          pcout << "hfpd: warning: " << w << std::endl;
        if (resumed)
          pcout << "hfpd: resumed from " << checkpoint_path() << " at step "
                << time.step_number() << " (t = " << time.current() << " s)"
                << std::endl;
      }

    // Names the step by the time it reaches, as the statistics do.
    const auto at_step = [](const unsigned int step, const double t) {
      std::ostringstream s;
      s << "step " << step << " (t = " << t << " s): ";
      return s.str();
    };
    // The kind's state at t = 0+, if it has one (consolidation: the
    // undrained response), is step 0.
    if (!resumed)
      {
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
      }
    if (!is_quiet() && prints_start)
      kind->print_start(pcout);

    while (!time.is_at_end())
      {
        const bool   adaptive = step_control.is_on();
        const double dt = adaptive ? time.next_step_size(step_control.step()) :
                                     time.next_step_size();
        const unsigned int step = time.step_number() + 1;
        StepResult<dim>    result;
        // An adaptive step can be rejected: the state before it is saved
        // (without waiting for the disk) to repeat it from.
        if (adaptive)
          {
            write_checkpoint(time, rollback_path(), false);
            step_control.begin_step(flow.pressure());
          }
        try
          {
            result =
              kind->advance(time.current(), dt, step, properties_changed);
          }
        catch (const NumericalError &e)
          {
            const auto verdict = adaptive ?
                                   step_control.assess_failure(dt, e.what()) :
                                   typename AdaptiveTimeStep<dim>::Verdict();
            if (!verdict.accepted)
              return reject(step, time.current() + dt, verdict);
            throw NumericalError(
              at_step(step, time.current() + dt) + e.what() +
              (adaptive ? " (at 'Time/Minimum time step')" : ""));
          }
        if (adaptive)
          {
            const auto verdict =
              step_control.assess(dt,
                                  dt < step_control.step() * (1 - 1e-12),
                                  flow.pressure(),
                                  result.bonds_broken);
            if (!verdict.accepted)
              return reject(step, time.current() + dt, verdict);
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
            if (!time.is_at_end())
              write_checkpoint(time);
            pcout << "hfpd: stopped by "
                  << (stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
                  << " after step " << step << " (t = " << time.current()
                  << " s of " << time.end() << " s)"
                  << (time.is_at_end() ? "" :
                                         "; checkpoint written, continue "
                                         "with --resume")
                  << "; the summary is of the steps taken" << std::endl;
            break;
          }
        if (!time.is_at_end() && (refines_ahead_of_zone(step, time.current()) ||
                                  checkpoint_due(step)))
          {
            write_checkpoint(time);
            return RunEnd::checkpointed;
          }
      }

    // At the end too, so that a later 'Time/End time' continues from here.
    const bool checkpoints =
      checkpoint_interval.steps > 0 || checkpoint_interval.seconds > 0;
    if (!stop_signal && checkpoints)
      write_checkpoint(time);
    // The refinements' own checkpoint is not one the run was asked for.
    if (!stop_signal && !checkpoints &&
        !scene.growth_region_extensions().empty() &&
        Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::remove(checkpoint_path());
    if (step_control.is_on() && Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::remove(rollback_path());
    if (check)
      check->print_summary(pcout);
    kind->print_summary(pcout);
    if (step_control.is_on())
      pcout << "Adaptive steps: " << time.step_number() << " taken, "
            << step_control.rejections() << " rejected and repeated"
            << std::endl;
    if (quasi_static && quasi_static->has_rigid_plate())
      print_plate_summary(time.current());
    if (scene.grows_zone() && quasi_static)
      {
        pcout << "PD zone: " << quasi_static->n_switched()
              << " finite element vertices became PD nodes; "
              << solid->n_global_peridynamic_nodes() << " PD nodes at the end";
        if (scene.zone_growth_remeshing)
          pcout << "; the mesh refined ahead of it "
                << scene.growth_region_extensions().size() << " time(s), "
                << flow.dof_handler().n_dofs() << " vertices at the end";
        pcout << std::endl;
      }
    print_timing();
    return stop_signal ? RunEnd::stopped : RunEnd::finished;
  }

  // @sect4{Checkpoints}
  //
  // A checkpoint is the state at the end of a step. After writing one the
  // run goes on from what it wrote, as a resumed run does (main() builds a
  // new problem from it): what the solvers keep between steps (the
  // multigrid hierarchies, a factorisation, the coupling's extrapolation)
  // is then rebuilt alike in both, and a resumed run repeats the
  // uninterrupted one bit for bit on the same number of ranks.
  template <int dim>
  std::string
  HydraulicFractureProblem<dim>::checkpoint_path() const
  {
    return prm.scene.output_directory + "/checkpoint.bin";
  }

  template <int dim>
  std::string
  HydraulicFractureProblem<dim>::rollback_path() const
  {
    return prm.scene.output_directory + "/rollback.bin";
  }

  // The rejection is printed in quiet runs too: the steps a run repeated
  // are part of what it did.
  template <int dim>
  RunEnd
  HydraulicFractureProblem<dim>::reject(
    const unsigned int                             step,
    const double                                   t,
    const typename AdaptiveTimeStep<dim>::Verdict &verdict)
  {
    repeat = verdict.retry;
    std::ostringstream s;
    s << std::setprecision(6) << "step " << step << " (t = " << t
      << " s): rejected, " << verdict.reason
      << "; repeated with dt = " << verdict.retry << " s";
    pcout << s.str() << std::endl;
    return RunEnd::rejected;
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::checkpoint_due(const unsigned int step) const
  {
    if (checkpoint_interval.steps > 0)
      return step % checkpoint_interval.steps == 0;
    if (checkpoint_interval.seconds > 0)
      return Utilities::MPI::broadcast(
        comm, since_checkpoint.wall_time() >= checkpoint_interval.seconds, 0);
    return false;
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::refines_ahead_of_zone(const unsigned int step,
                                                       const double       t)
  {
    if (!scene.zone_growth_remeshing || !quasi_static ||
        !quasi_static->zone_growth())
      return false;
    const auto box = quasi_static->zone_growth()->region_extension();
    if (!box)
      return false;
    scene.extend_growth_region(
      std::vector<std::pair<Point<dim>, Point<dim>>>{*box});
    // Its own precision: the progress lines change the stream's.
    std::ostringstream s;
    s << std::setprecision(6) << "step " << step << " (t = " << t
      << " s): the PD zone nears the edge of its growth region; the mesh is "
         "refined to dx in ["
      << box->first << "] - [" << box->second << "] (refinement "
      << scene.growth_region_extensions().size() << ")";
    pcout << s.str() << std::endl;
    return true;
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::write_checkpoint(TimeGrid          &time,
                                                  const std::string &path,
                                                  const bool         durable)
  {
    TimerOutput::Scope t(timer, "checkpoint");
    Checkpoint<dim>    checkpoint(flow.dof_handler(),
                               scene.lower_left,
                               scene.dx,
                               comm);
    serialize(checkpoint, time);
    checkpoint.write(path.empty() ? checkpoint_path() : path, durable);
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::resume_from_checkpoint(TimeGrid &time)
  {
    const bool exists =
      Utilities::MPI::broadcast(comm, std::filesystem::exists(start_path()), 0);
    if (!exists)
      {
        if (start == RunStart::checkpoint || start == RunStart::rollback)
          throw NumericalError("the checkpoint just written, " + start_path() +
                               ", has gone.");
        pcout << "hfpd: --resume: no checkpoint in "
              << prm.scene.output_directory << "/; starting at t = 0"
              << std::endl;
        return false;
      }
    TimerOutput::Scope t(timer, "checkpoint");
    Checkpoint<dim>    checkpoint(
      flow.dof_handler(), scene.lower_left, scene.dx, comm, start_path());
    serialize(checkpoint, time);
    if (time.current() > time.end() * (1 + 1e-12))
      throw InputError(
        "cannot resume: the checkpoint is at t = " +
        std::to_string(time.current()) +
        " s, beyond 'Time/End time' = " + std::to_string(time.end()) + " s.");
    return true;
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::serialize(Checkpoint<dim> &checkpoint,
                                           TimeGrid        &time)
  {
    // The entries a resumed run may change: how long it runs and what it
    // shows, not what it computes.
    const std::set<std::string> may_change = {"Scene/Output directory",
                                              "Time/End time",
                                              "Output/Checkpoint interval",
                                              "Output/Output interval",
                                              "Output/Screen",
                                              "Output/Timing",
                                              "Output/Write VTU"};
    const auto                 &now        = parameter_entries;
    std::vector<std::string>    paths, values;
    for (const auto &[path, value] : now)
      {
        paths.push_back(path);
        values.push_back(value);
      }
    checkpoint.texts("parameter paths", paths);
    checkpoint.texts("parameter values", values);
    for (std::size_t k = 0; k < paths.size(); ++k)
      {
        const auto &path  = paths[k];
        const auto &value = values.at(k);
        const auto  it    = now.find(path);
        if (!may_change.count(path) && (it == now.end() || it->second != value))
          throw InputError(
            "cannot resume from " + checkpoint_path() +
            ": it was written with '" + path + "' = '" + value +
            "', the scene now has '" +
            (it == now.end() ? std::string("(no such entry)") : it->second) +
            "'. Only 'Time/End time', 'Scene/Output directory' and the "
            "Output entries Checkpoint interval, Output interval, Screen, "
            "Timing and Write VTU may change; run without --resume to start "
            "again.");
      }
    // Read back by setup(), before the mesh is made: loading leaves the
    // scene's as they are.
    auto extensions = scene.growth_region_extensions();
    checkpoint.boxes("scene/growth region extensions", extensions);
    time.serialize(checkpoint);
    flow.serialize(checkpoint);
    if (step_control.is_on())
      step_control.serialize(checkpoint, flow.pressure());
    if (quasi_static)
      quasi_static->serialize(checkpoint);
    else if (solid)
      solid->serialize(checkpoint);
    kind->serialize(checkpoint);
    if (check)
      check->serialize(checkpoint);
    output->serialize(checkpoint);
    if (checkpoint.saving())
      return;
    if (solid)
      update_properties(true);
    properties_changed = true;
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
  HydraulicFractureProblem<dim>::print_timing() const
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
      pcout << "Wall time: " << std::setprecision(3) << wall.wall_time() << " s"
            << std::endl;
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::is_quiet() const
  {
    return prm.output.screen == ScreenOutput::quiet;
  }

  template <int dim>
  int
  run_scene(const Parameters       &prm,
            const ParameterHandler &prm_handler,
            const MPI_Comm          comm,
            const bool              resume)
  {
    ConditionalOStream pcout(std::cout,
                             Utilities::MPI::this_mpi_process(comm) == 0);
    // Each rank times itself (MPI_COMM_SELF); print_wall_time_statistics()
    // gathers min/avg/max over the ranks at the end. A timer on the world
    // communicator would print a warning whenever an input error unwinds.
    TimerOutput timer(pcout, TimerOutput::never, TimerOutput::wall_times);
    Timer       wall;
    auto        start       = resume ? RunStart::resume : RunStart::fresh;
    double      repeat_step = 0;
    while (true)
      {
        HydraulicFractureProblem<dim> problem(
          prm, prm_handler, comm, timer, wall, start, repeat_step);
        const auto end = problem.run();
        if (end == RunEnd::stopped)
          return StopRequest::exit_code;
        if (end == RunEnd::finished)
          return 0;
        start =
          end == RunEnd::rejected ? RunStart::rollback : RunStart::checkpoint;
        repeat_step = problem.repeat_step();
      }
  }

  template class HydraulicFractureProblem<2>;
  template class HydraulicFractureProblem<3>;
  template int
  run_scene<2>(const Parameters &,
               const ParameterHandler &,
               const MPI_Comm,
               const bool);
  template int
  run_scene<3>(const Parameters &,
               const ParameterHandler &,
               const MPI_Comm,
               const bool);
} // namespace hfpd
