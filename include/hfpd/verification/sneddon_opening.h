// hfpd: paper Ex. 3 (Sect. 4.3): the opening of a pressurised straight crack
// against Sneddon's solution, and the pressure at which it starts to grow
// against Griffith's.
#ifndef hfpd_sneddon_opening_h
#define hfpd_sneddon_opening_h

#include <deal.II/base/conditional_ostream.h>

#include <hfpd/line_segment.h>
#include <hfpd/output/csv_file.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/verification/exact_solution_check.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// Sneddon's half opening (Eq. 4.5) of a crack of half length l_c under
  /// the pressure p in plane strain: u(x) = (2 p l_c/E') sqrt(1 - x^2/l_c^2),
  /// E' = E/(1 - nu^2), x from the crack's centre.
  double
  sneddon_half_opening(const double x,
                       const double p,
                       const double l_c,
                       const double E,
                       const double nu);

  /// Griffith's critical pressure of that crack, sqrt(E' Gc/(pi l_c)).
  double
  griffith_pressure(const double E,
                    const double nu,
                    const double Gc,
                    const double l_c);

  /// The half opening is measured on the first initial crack, which must be
  /// straight and lie between two node rows (a horizontal crack between
  /// rows in this version): half the jump of the normal displacement
  /// between the node rows just above and just below it, at each node x;
  /// under a remote stress less the uncracked body's share of that jump.
  template <int dim>
  class SneddonOpening : public ExactSolutionCheck<dim>
  {
  public:
    /// Throws InputError unless the scene is 'pressure driven' with a
    /// horizontal first initial crack between two node rows.
    SneddonOpening(const Scene<dim> &scene, const Parameters &prm);

    /// The notch: the fracture zone and the initial cracks' ends at the
    /// start; a fracture cell beyond it is propagation.
    void
    setup(const SceneFields<dim> &fields) override;

    /// 'Verification/Check times'.
    std::vector<double>
    stop_times() const override;

    /// The initiation (the first step that breaks bonds) before the opening
    /// at a check time: a check in the step that breaks the first bonds then
    /// knows that its stretch is no longer a first-break estimate. Then the
    /// propagation and the tips.
    void
    after_step(const TimeGrid        &time,
               const double           dt,
               const StepResult<dim> &result,
               CsvFile               &csv) override;

    void
    print_summary(ConditionalOStream &out) const override;

    void
    serialize(Checkpoint<dim> &checkpoint) override;

    /// The load the check reports at time @p t: the crack pressure, or the
    /// remote stress of a dry crack ('Verification/Remote stress').
    double
    load(const double t) const;

  private:
    /// Compare the opening under the crack pressure @p p at @p time with
    /// Sneddon's; rows 'half_opening' into @p csv. Also the largest stretch
    /// of an intact bond: while nothing has broken and the load is
    /// proportional to p (a sealed crack), the first bond breaks at
    /// p s_c/s_max, the row 'first_break_estimate' (reference: Griffith's
    /// pressure), whatever the time step.
    void
    record_opening(const PeridynamicSolid<dim> &solid,
                   const std::vector<double>   &u,
                   const double                 time,
                   const double                 p,
                   const double                 s_c,
                   CsvFile                     &csv);

    /// The first step that breaks bonds: the row 'initiation_pressure'.
    void
    record_initiation(const double time,
                      const double p,
                      const double dp,
                      CsvFile     &csv);

    /// The first step in which the fracture zone reaches a cell beyond the
    /// notch: the row 'propagation_pressure' (reference: Griffith's).
    void
    record_propagation(const double time, const double p, CsvFile &csv);

    /// A verification.csv row at the crack's centre.
    std::vector<double>
    centre_row(const double time,
               const double computed,
               const double reference) const;

    struct Check
    {
      double     time, pressure;
      double     max_relative_error; // max over |x| <= 0.8 l_c of |u/u_S - 1|
      double     centre_opening, centre_reference;
      double     s_c, largest_stretch, first_break_estimate;
      Point<dim> largest_stretch_from, largest_stretch_to;
    };
    const Scene<dim>         &scene;
    const SceneFields<dim>   *fields = nullptr;
    std::pair<double, double> notch; // x extent at the start
    const Parameters         &prm;
    LineSegment               crack;
    double                    l_c, x_c, y_c, y_above, y_below;
    bool                      remote; // the load is a remote stress
    std::string        load_name; // "p" (crack pressure) or "sigma" (remote)
    std::vector<Check> checks;
    double             initiation_time = -1, initiation_pressure = 0,
           initiation_resolution = 0;
    double propagation_time = -1, propagation_pressure = 0;
    double tip_min = 0, tip_max = 0;
  };
} // namespace hfpd

#endif
