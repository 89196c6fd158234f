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

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/output/run_output.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/scene.h>
#include <hfpd/scene_fields.h>
#include <hfpd/scene_kinds/scene_kind.h>
#include <hfpd/verification/exact_solution_check.h>

#include <memory>
#include <string>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class HydraulicFractureProblem
  {
  public:
    /// Builds and validates the scene, the scene kind and the check; throws
    /// InputError before anything is written.
    HydraulicFractureProblem(const Parameters       &prm,
                             const ParameterHandler &prm_handler,
                             const MPI_Comm          comm);

    /// Sets up and runs the scene from t = 0 to 'Time/End time', or to the
    /// end of the step in which SIGINT or SIGTERM arrived (StopRequest).
    void
    run();

    /// The signal that ended the run early, 0 if it ran to its end.
    int
    stopped_by() const
    {
      return stop_signal;
    }

  private:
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
    print_timing(const double wall_time) const;
    bool
    is_quiet() const;

    const Parameters                         &prm;
    const ParameterHandler                   &prm_handler;
    MPI_Comm                                  comm;
    ConditionalOStream                        pcout;
    TimerOutput                               timer;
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
    bool                                      properties_changed = true;
    int                                       stop_signal        = 0;
    std::unique_ptr<SceneFields<dim>>         fields;
    std::unique_ptr<RunOutput<dim>>           output;
  };

  /// Peak resident memory summed over the ranks [bytes].
  double
  peak_memory_over_ranks(const MPI_Comm comm);
} // namespace hfpd

#endif
