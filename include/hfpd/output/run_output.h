// hfpd: what a run writes into its output folder: used_parameters.prm,
// statistics.csv (a row per step: the common columns, then the scene
// kind's by name), probes.csv, the sample lines at 'Output/Sample times',
// verification.csv (rows from the exact-solution check), and the VTU/PVTU
// files with their .pvd time records for the mesh fields and the PD nodes.
#ifndef hfpd_run_output_h
#define hfpd_run_output_h

#include <deal.II/base/parameter_handler.h>

#include <hfpd/output/checkpoint.h>
#include <hfpd/output/csv_file.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene_fields.h>
#include <hfpd/step_result.h>
#include <hfpd/time_grid.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hfpd
{
  template <int dim>
  class RunOutput
  {
  public:
    /// The evaluation points of the probes and sample lines are located
    /// here; nothing is written yet.
    RunOutput(const SceneFields<dim> &fields);

    /// Create the folder (only once the input has passed every check) with
    /// the parameters actually used, so that a run can always be repeated,
    /// and the CSV files' headers; @p kind_columns after the common ones.
    void
    open(const ParameterHandler         &prm_handler,
         const std::vector<std::string> &kind_columns,
         const bool                      with_verification);

    /// A row of statistics.csv and of probes.csv. The fluid balance is
    /// cumulative: stored = sum of int s (p^{n+1} - p^n) over the steps
    /// (int s (p - p_0) while s stays fixed) plus the skeleton's volume
    /// change must equal the volume injected (sources and flux sides) plus
    /// the inflow through pressure sides, the Darcy inflow and the pressure
    /// stabilisation's (stabilisation_volume, 0 without it). Its relative
    /// error is what the solvers left.
    void
    record_step(const unsigned int     step,
                const double           time,
                const double           dt,
                const StepResult<dim> &result);

    /// The cumulative relative fluid-balance error after the last
    /// record_step().
    double
    balance_error() const
    {
      return last_balance_error;
    }

    /// The sample lines, where @p time is one of 'Output/Sample times'.
    void
    record_samples(const TimeGrid &time);

    /// Write or read the cumulative volumes, the VTU records and the
    /// CSV files' lengths. Read before open(), which then cuts each CSV
    /// file to its length at the checkpoint and appends: a resumed run's
    /// rows follow the checkpoint's without a gap or a repeat.
    void
    serialize(Checkpoint<dim> &checkpoint);

    /// The mesh fields (and the PD nodes) for ParaView at @p time.
    void
    write_vtu(const double time);

    /// verification.csv, for the exact-solution check.
    CsvFile &
    verification()
    {
      return verification_file;
    }

    const std::string &
    directory() const
    {
      return output_dir;
    }

  private:
    bool
    has_plate() const
    {
      return fields.quasi_static && fields.quasi_static->has_rigid_plate();
    }

    const SceneFields<dim>                           &fields;
    const std::string                                 output_dir;
    std::vector<std::string>                          kind_columns;
    CsvFile                                           statistics, probes;
    CsvFile                                           verification_file;
    std::unique_ptr<PointEvaluator<dim>>              probe_evaluator;
    std::vector<std::unique_ptr<PointEvaluator<dim>>> line_evaluators;
    std::vector<std::pair<double, std::string>> solution_records, node_records;
    unsigned int                                vtu_counter = 0;
    double injected = 0, boundary_inflow = 0, stored = 0,
           stabilisation      = 0; // cumulative
    double last_balance_error = 0;
    /// The CSV files' lengths at the checkpoint resumed from (statistics,
    /// probes, verification), empty in a run from t = 0.
    std::vector<double> resume_sizes;
  };
} // namespace hfpd

#endif
