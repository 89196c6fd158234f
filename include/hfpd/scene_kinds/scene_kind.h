// hfpd: a scene kind, the physics one scene solves ('Scene/Kind'). The
// driver (HydraulicFractureProblem) owns the mesh, the flow, the PD nodes,
// the output and the one time loop; each step it asks the kind to advance
// and then records what the step did. A kind is one file under
// source/scene_kinds/ that registers itself by name with
// HFPD_REGISTER_SCENE_KIND; doc/architecture.md shows how to add one.
#ifndef hfpd_scene_kind_h
#define hfpd_scene_kind_h

#include <deal.II/base/conditional_ostream.h>

#include <hfpd/output/checkpoint.h>
#include <hfpd/parameters.h>
#include <hfpd/plugin_registry.h>
#include <hfpd/scene.h>
#include <hfpd/scene_fields.h>
#include <hfpd/step_result.h>

#include <algorithm>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class SceneKind
  {
  public:
    virtual ~SceneKind() = default;

    /// What the kind needs of the scene beyond Scene's own checks; throws
    /// InputError (before anything is written). First the checks that
    /// follow from needs_solid(), accepts_fe_pore_force() and
    /// accepts_force_plate(), then the kind's own check_scene(). Every
    /// kind takes a hybrid solid and a graded mesh.
    void
    check(const Scene<dim> &scene, const Parameters &prm) const;

    /// Whether the kind can apply 'Solid/Pore pressure force' = finite
    /// element or peridynamic dilatation (a Q1 pressure pushes no crack
    /// faces apart, and the intact families' dilatation holds no crack's
    /// volume, so only where cracks do not open).
    virtual bool
    accepts_fe_pore_force() const
    {
      return false;
    }

    /// Whether the kind finds a force-loaded 'rigid plate''s displacement
    /// (its solid solves go through QuasiStaticSolver::solve() or
    /// MonolithicCoupledStep, which balance the plate).
    virtual bool
    accepts_force_plate() const
    {
      return false;
    }

    /// Whether the scene solves a quasi-static solid (PD nodes everywhere,
    /// QuasiStaticSolver); without one, PD nodes exist only for cracks.
    virtual bool
    needs_solid() const = 0;

    /// Builds the kind's own solvers once the driver's fields are set up.
    /// The fields outlive the kind's use of them.
    virtual void
    setup(SceneFields<dim> &fields) = 0;

    /// The names of the kind's own statistics.csv columns, after the common
    /// ones.
    virtual std::vector<std::string>
    statistics_columns() const = 0;

    /// A step at t = 0 before the time loop, recorded as step 0 (the
    /// consolidation's undrained response), or none.
    virtual std::optional<StepResult<dim>>
    initial_step(const bool /*properties_changed*/)
    {
      return {};
    }

    /// Printed once after the start has been written (what was built).
    virtual void
    print_start(ConditionalOStream &) const
    {}

    /// One step from @p time to @p time + @p dt; @p properties_changed:
    /// the element properties changed since the last step. Throws
    /// NumericalError; the driver adds the step and the time.
    virtual StepResult<dim>
    advance(const double       time,
            const double       dt,
            const unsigned int step,
            const bool         properties_changed) = 0;

    /// Whether damage and aperture are mapped to the element properties
    /// after each step (the crack can grow or open).
    virtual bool
    updates_properties() const = 0;

    /// The kind's statistics.csv columns for the step just taken, by the
    /// names of statistics_columns(); called once the driver has mapped the
    /// step's damage and aperture to the element properties, so that the
    /// crack's new extent is seen.
    virtual std::vector<std::pair<std::string, double>>
    step_columns(const double time) = 0;

    /// Whether this step must be written to VTU whatever the output
    /// interval.
    virtual bool
    must_write(const StepResult<dim> &) const
    {
      return false;
    }

    /// After the step has been recorded: @p balance_error, the cumulative
    /// relative fluid-balance error; @p sample_time, whether this is one of
    /// 'Output/Sample times'.
    virtual void
    after_step(const double, const StepResult<dim> &, const double, const bool)
    {}

    /// The progress line of an output step.
    virtual void
    print_progress(ConditionalOStream    &out,
                   const unsigned int     step,
                   const double           time,
                   const StepResult<dim> &result) const = 0;

    /// Printed at the end of the run.
    virtual void
    print_summary(ConditionalOStream &) const
    {}

    /// Write or read what the kind keeps across steps (its coupling's
    /// previous step, its history for the summary), after setup(). What
    /// the driver owns (the flow, the solid, the output) it serializes
    /// itself.
    virtual void
    serialize(Checkpoint<dim> &)
    {}

    using Registry = PluginRegistry<SceneKind<dim>, const Parameters &>;

    /// The kinds by name ('Scene/Kind').
    static Registry &
    registry();

  protected:
    /// The kind's own requirements of the scene (InputError).
    virtual void
    check_scene(const Scene<dim> &) const
    {}
  };

  /// Insert @p entry into a kind's statistics @p columns after the column
  /// named @p after, for an optional column beside its kin; @p columns are
  /// names (statistics_columns()) or (name, value) pairs (step_columns()),
  /// so that both put it in the same place.
  template <typename Entry>
  void
  insert_column_after(std::vector<Entry> &columns,
                      const std::string  &after,
                      Entry               entry)
  {
    const auto named = [&](const Entry &c) {
      if constexpr (std::is_same_v<Entry, std::string>)
        return c == after;
      else
        return c.first == after;
    };
    const auto at = std::find_if(columns.begin(), columns.end(), named);
    AssertThrow(at != columns.end(),
                dealii::ExcMessage("no statistics column '" + after + "'"));
    columns.insert(at + 1, std::move(entry));
  }
} // namespace hfpd

/// Registers the kind template @p Class (constructed from the Parameters;
/// the macro stands inside namespace hfpd, after the class)
/// under @p name at @p position in 'Scene/Kind''s list, in 2D and 3D;
/// @p declare declares its own .prm subsection (or nullptr).
#define HFPD_REGISTER_SCENE_KIND(Class, position, name, description, declare) \
  namespace                                                                   \
  {                                                                           \
    template <int dim>                                                        \
    bool register_##Class()                                                   \
    {                                                                         \
      return hfpd::SceneKind<dim>::registry().add(                            \
        {position,                                                            \
         name,                                                                \
         description,                                                         \
         declare,                                                             \
         [](const hfpd::Parameters &prm) {                                    \
           return std::unique_ptr<hfpd::SceneKind<dim>>(                      \
             std::make_unique<Class<dim>>(prm));                              \
         }});                                                                 \
    }                                                                         \
    const bool Class##_registered_2d = register_##Class<2>();                 \
    const bool Class##_registered_3d = register_##Class<3>();                 \
  }

#endif
