// hfpd: the scene driver. Owns the mesh, the PD nodes, the coupling and the
// flow solver; runs the time loop and writes the results. Read it like a
// deal.II tutorial step: source/hydraulic_fracture_problem.cc.
#ifndef hfpd_hydraulic_fracture_problem_h
#define hfpd_hydraulic_fracture_problem_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupled/fluid_driven_history.h>
#include <hfpd/coupled/monolithic_consolidation.h>
#include <hfpd/coupled/staggered_hydraulic_fracture.h>
#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/output/csv_file.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene.h>
#include <hfpd/verification/one_dimensional_consolidation.h>
#include <hfpd/verification/sneddon_opening.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class HydraulicFractureProblem
  {
  public:
    /// Builds and validates the scene; throws InputError before anything is
    /// written.
    HydraulicFractureProblem(const Parameters       &prm,
                             const ParameterHandler &prm_handler,
                             const MPI_Comm          comm);

    /// Runs the scene kind named in 'Scene/Kind'.
    void
    run();

  private:
    void
    setup();
    void
    prepare_verification();
    void
    open_output();
    void
    run_flow_only();
    void
    run_pressure_driven();
    void
    run_consolidation();
    void
    run_fluid_driven();
    /// Step 3 of the staggered chart: damage (if bonds broke), aperture
    /// (with 'Aperture model = from bonds') and the element properties;
    /// sets properties_changed.
    void
    update_properties(const bool bonds_broke);
    /// The fluid-driven columns of statistics.csv for this step.
    std::vector<double>
    fluid_driven_columns(
      const typename StaggeredHydraulicFracture<dim>::Report &report);
    /// Component @p d of the displacement as a ghosted Q1 field.
    TrilinosWrappers::MPI::Vector
    displacement_component(const unsigned int d) const;
    /// The time step from @p time: 'Time step', or 'Refined time step'
    /// after 'Refine after'; shortened to land on the next stop.
    double
    step_size(const double time, const std::vector<double> &stops) const;
    /// The times the loop lands on exactly: the end, sample and
    /// verification times, the refinement time.
    std::vector<double>
    stop_times() const;
    /// Whether @p time is one of 'Output/Sample times'.
    bool
    is_sample_time(const double time) const;
    /// Prescribe the crack pressure on the DoFs of the fracture-zone cells.
    void
    update_crack_nodes();
    /// x extent [min, max] of the fracture-zone cells over all ranks.
    std::pair<double, double>
    fracture_zone_extent() const;
    void
    update_damage_field();
    void
    write_vtu(const double time);
    void
    record_step(const unsigned int                         step,
                const double                               time,
                const double                               dt,
                const typename DarcyFlow<dim>::StepReport &report,
                const std::vector<double>                 &solid_columns = {});
    void
    record_samples(const double time);
    void
    print_verification_summary() const;
    bool
    is_quiet() const
    {
      return prm.output.screen == ScreenOutput::quiet;
    }

    const Parameters                         &prm;
    const ParameterHandler                   &prm_handler;
    MPI_Comm                                  comm;
    ConditionalOStream                        pcout;
    TimerOutput                               timer;
    Scene<dim>                                scene;
    parallel::distributed::Triangulation<dim> tria;
    DarcyFlow<dim>                            flow;
    DamagePermeabilityCoupling<dim>           coupling;
    std::unique_ptr<PeridynamicSolid<dim>>    solid;
    std::unique_ptr<QuasiStaticSolver<dim>>   quasi_static;
    std::unique_ptr<MonolithicConsolidation<dim>> consolidation;
    std::unique_ptr<StaggeredHydraulicFracture<dim>> staggered;
    std::unique_ptr<SneddonOpening<dim>>      sneddon;
    std::unique_ptr<OneDimensionalConsolidation<dim>> column;
    std::unique_ptr<PointEvaluator<dim>> column_pressure_points,
      column_displacement_points;
    TrilinosWrappers::MPI::Vector             node_damage; // ghosted
    TrilinosWrappers::MPI::Vector             node_aperture; // ghosted
    /// Fluid driven: the first injection point, and the two points half a
    /// cell either side of the crack there (the crack mouth).
    std::unique_ptr<PointEvaluator<dim>> injection_point, mouth_points;
    Tensor<1, dim>                       mouth_normal;
    std::unique_ptr<FluidDrivenHistory>  fluid_driven_history;
    bool                                      properties_changed = true;

    // Output.
    std::string                                 output_dir;
    std::vector<std::pair<double, std::string>> solution_records, node_records;
    unsigned int                                vtu_counter = 0;
    CsvFile                              statistics, probes, verification;
    std::unique_ptr<PointEvaluator<dim>> probe_evaluator;
    std::vector<std::unique_ptr<PointEvaluator<dim>>> line_evaluators;
    double injected = 0, boundary_inflow = 0, stored = 0; // cumulative volumes
    double last_balance_error = 0;

    // Verification against an exact solution (paper Ex. 2).
    struct VerificationTime
    {
      double T_d, time;
      double max_error = -1;
    };
    std::vector<VerificationTime>        verification_times;
    std::unique_ptr<PointEvaluator<dim>> verification_evaluator;
    double                               crack_length = 0;
  };

  /// Peak resident memory summed over the ranks [bytes].
  double
  peak_memory_over_ranks(const MPI_Comm comm);
} // namespace hfpd

#endif
