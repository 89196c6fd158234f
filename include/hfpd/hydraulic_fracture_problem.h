// hfpd: the scene driver. Owns the mesh, the PD nodes, the coupling, the
// flow solver and the output; runs the one time loop, in which the scene
// kind ('Scene/Kind') advances each step and the exact-solution check
// ('Verification/Exact solution') compares. Read it like a deal.II
// tutorial step: source/hydraulic_fracture_problem.cc.
#ifndef hfpd_hydraulic_fracture_problem_h
#define hfpd_hydraulic_fracture_problem_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/adaptive_time_step.h>
#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/output/checkpoint.h>
#include <hfpd/output/run_output.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/scene.h>
#include <hfpd/scene_fields.h>
#include <hfpd/scene_kinds/scene_kind.h>
#include <hfpd/time_grid.h>
#include <hfpd/verification/exact_solution_check.h>

#include <map>
#include <memory>
#include <string>

namespace hfpd
{
  using namespace dealii;

  /// Where a run starts.
  enum class RunStart
  {
    /// At t = 0 (an old checkpoint in the output folder is removed).
    fresh,
    /// From the output folder's checkpoint, if there is one ('hfpd
    /// SCENE.prm --resume'), else at t = 0.
    resume,
    /// From the checkpoint just written (the in-memory restart after a
    /// checkpoint), without printing the start again.
    checkpoint,
    /// From the state saved before a rejected adaptive step, to repeat it
    /// shorter.
    rollback
  };

  /// How run() ended.
  enum class RunEnd
  {
    /// At 'Time/End time'.
    finished,
    /// After writing a checkpoint; the caller continues from it with a new
    /// problem (RunStart::checkpoint).
    checkpointed,
    /// By SIGINT or SIGTERM (stopped_by()), after writing a checkpoint.
    stopped,
    /// An adaptive step was rejected; the caller repeats it from the state
    /// saved before it (RunStart::rollback) with repeat_step().
    rejected
  };

  template <int dim>
  class HydraulicFractureProblem
  {
  public:
    /// Builds and validates the scene, the scene kind and the check; throws
    /// InputError before anything is written. @p timer and @p wall time
    /// the whole run, over its restarts. @p repeat_step: with
    /// RunStart::rollback, the length to repeat the rejected step with.
    HydraulicFractureProblem(const Parameters       &prm,
                             const ParameterHandler &prm_handler,
                             const MPI_Comm          comm,
                             TimerOutput            &timer,
                             const Timer            &wall,
                             const RunStart          start = RunStart::fresh,
                             const double            repeat_step = 0);

    /// Sets up and runs the scene from t = 0 (or the checkpoint) to
    /// 'Time/End time', to the next checkpoint, or to the end of the step in
    /// which SIGINT or SIGTERM arrived (StopRequest).
    RunEnd
    run();

    /// The signal that ended the run early, 0 if it ran to its end.
    int
    stopped_by() const
    {
      return stop_signal;
    }

    /// The checkpoint's file in the output folder.
    std::string
    checkpoint_path() const;

    /// After RunEnd::rejected: the length to repeat the step with.
    double
    repeat_step() const
    {
      return repeat;
    }

  private:
    /// Write or read the whole state; reading refuses a checkpoint of a
    /// scene whose entries changed, other than those a resume may change.
    void
    serialize(Checkpoint<dim> &checkpoint, TimeGrid &time);
    /// The state saved before each adaptive step, in the output folder.
    std::string
    rollback_path() const;
    /// The checkpoint or the rollback file this run starts from.
    std::string
    start_path() const
    {
      return start == RunStart::rollback ? rollback_path() : checkpoint_path();
    }
    /// Print why step @p step (to @p t) was rejected and keep its repeat.
    RunEnd
    reject(const unsigned int                             step,
           const double                                   t,
           const typename AdaptiveTimeStep<dim>::Verdict &verdict);
    /// Read the checkpoint into the set-up problem; false (at t = 0) if
    /// RunStart::resume finds none.
    bool
    resume_from_checkpoint(TimeGrid &time);
    /// To checkpoint_path() unless @p path is given; @p durable:
    /// Checkpoint::write().
    void
    write_checkpoint(TimeGrid          &time,
                     const std::string &path    = "",
                     const bool         durable = true);
    /// Whether a checkpoint is due after @p step (the same on every rank).
    bool
    checkpoint_due(const unsigned int step) const;
    /// With 'Peridynamics/PD zone growth remeshing': whether the zone has
    /// come near the edge of its growth region after @p step, in which
    /// case the region is widened (the next problem's mesh is refined
    /// there) and the change printed. The same on every rank.
    bool
    refines_ahead_of_zone(const unsigned int step, const double t);

    /// Whether the scene has PD nodes: for its cracks' damage or for a
    /// solid the kind solves ("model only what a scene requires").
    bool
    creates_pd_nodes() const;

    void
    setup();
    /// After a step: damage (if bonds broke), aperture (with 'Aperture
    /// model = from bonds') and the element properties; sets
    /// properties_changed.
    void
    update_properties(const bool bonds_broke);
    void
    update_damage_field();
    /// The statistics, samples and the check's comparison of a step.
    void
    record(const TimeGrid &time, const double dt, StepResult<dim> &result);
    void
    print_banner() const;
    void
    print_plate_summary(const double t) const;
    void
    print_timing() const;
    bool
    is_quiet() const;

    const Parameters       &prm;
    const ParameterHandler &prm_handler;
    MPI_Comm                comm;
    ConditionalOStream      pcout;
    TimerOutput            &timer;
    const Timer            &wall;
    const RunStart          start;
    AdaptiveTimeStep<dim>   step_control;
    double                  repeat;
    /// The entries as used, for the checkpoints (the state saved before
    /// each adaptive step too, where printing and parsing them each time
    /// was a tenth of the cost).
    const std::map<std::string, std::string>  parameter_entries;
    const CheckpointInterval                  checkpoint_interval;
    Timer                                     since_checkpoint;
    Scene<dim>                                scene;
    std::unique_ptr<SceneKind<dim>>           kind;
    std::unique_ptr<ExactSolutionCheck<dim>>  check;
    parallel::distributed::Triangulation<dim> tria;
    DarcyFlow<dim>                            flow;
    DamagePermeabilityCoupling<dim>           coupling;
    std::unique_ptr<PeridynamicSolid<dim>>    solid;
    std::unique_ptr<QuasiStaticSolver<dim>>   quasi_static;
    TrilinosWrappers::MPI::Vector             node_damage;   // ghosted
    TrilinosWrappers::MPI::Vector             node_aperture; // ghosted
    /// The nodes' broken neighbour bonds, with 'Crack volume coupling = cut
    /// cells' (crack_cut_cells.h); ghosted.
    TrilinosWrappers::MPI::Vector     node_cut_masks;
    bool                              properties_changed = true;
    int                               stop_signal        = 0;
    std::unique_ptr<SceneFields<dim>> fields;
    std::unique_ptr<RunOutput<dim>>   output;
  };

  /// Runs the scene of @p prm from t = 0 (or, with @p resume, from the
  /// output folder's checkpoint) to its end, going on after each checkpoint
  /// with a problem built from it; returns the exit code (0, or
  /// StopRequest::exit_code). Throws InputError and NumericalError.
  template <int dim>
  int
  run_scene(const Parameters       &prm,
            const ParameterHandler &prm_handler,
            const MPI_Comm          comm,
            const bool              resume = false);

  /// Peak resident memory summed over the ranks [bytes].
  double
  peak_memory_over_ranks(const MPI_Comm comm);
} // namespace hfpd

#endif
