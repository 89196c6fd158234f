// @sect3{The consolidation scene kind (paper Sect. 3.4.1, Ex. 1)}
//
// The skeleton and the pore fluid in one system each step
// (MonolithicCoupledStep). The loads act from t = 0+: the first solve
// is the undrained response (dt = 0, no time for the fluid to move), the
// state from which the theta scheme starts. Bonds do not break, so the
// element properties never change.
#include <hfpd/coupled/monolithic_coupled_step.h>
#include <hfpd/scene_kinds/scene_kind.h>

#include <iomanip>
#include <memory>

namespace hfpd
{
  namespace
  {
    template <int dim>
    class Consolidation : public SceneKind<dim>
    {
    public:
      Consolidation(const Parameters &prm)
        : prm(prm)
      {}

      bool
      needs_solid() const override
      {
        return true;
      }

      bool
      accepts_fe_pore_force() const override
      {
        return true;
      }

      bool
      accepts_force_plate() const override
      {
        return true;
      }

      /// Bonds do not break here (nothing calls for growth).
      void
      check_scene(const Scene<dim> &scene) const override
      {
        if (scene.grows_zone())
          throw InputError(
            "entry 'Peridynamics/PD zone growth margin' = " +
            scene.zone_growth_margin_text +
            ": scene kind 'consolidation' breaks no bonds, so its PD zone "
            "does not grow; set the margin to 0 and give the zone in 'PD "
            "zone'.");
      }

      void
      setup(SceneFields<dim> &f) override
      {
        fields = &f;
        consolidation =
          std::make_unique<MonolithicCoupledStep<dim>>(f.flow,
                                                       *f.quasi_static,
                                                       prm);
      }

      std::vector<std::string>
      statistics_columns() const override
      {
        return {"skeleton_volume_change", "residual_u", "residual_p"};
      }

      std::optional<StepResult<dim>>
      initial_step(const bool properties_changed) override
      {
        return advance(0., 0., 0, properties_changed);
      }

      void
      print_start(ConditionalOStream &out) const override
      {
        out << "u-p system: " << consolidation->n_unknowns()
            << " unknowns, MUMPS "
            << (consolidation->is_symmetric() ? "LDL^T" : "LU") << ", "
            << consolidation->factor_entries() << " entries in the factors"
            << std::endl;
      }

      StepResult<dim>
      advance(const double       time,
              const double       dt,
              const unsigned int step,
              const bool         properties_changed) override
      {
        TimerOutput::Scope t(fields->timer, "consolidation step (u-p solve)");
        report = consolidation->advance(
          time, dt, fields->coupling, properties_changed, step);
        StepResult<dim> result;
        result.flow = report.flow;
        return result;
      }

      bool
      updates_properties() const override
      {
        return false;
      }

      std::vector<std::pair<std::string, double>>
      step_columns(const double) override
      {
        return {{"skeleton_volume_change", report.flow.skeleton_change},
                {"residual_u", report.residual_u},
                {"residual_p", report.residual_p}};
      }

      void
      print_progress(ConditionalOStream &out,
                     const unsigned int  step,
                     const double        time,
                     const StepResult<dim> &) const override
      {
        out << "step " << std::setw(6) << step << "  t = " << std::scientific
            << std::setprecision(4) << time << " s  u-p solves "
            << report.iterations << ", |r_u| " << std::setprecision(2)
            << report.residual_u << ", |r_p| " << report.residual_p
            << std::endl;
      }

    private:
      const Parameters                           &prm;
      SceneFields<dim>                           *fields = nullptr;
      std::unique_ptr<MonolithicCoupledStep<dim>> consolidation;
      typename MonolithicCoupledStep<dim>::Report report;
    };
  } // namespace

  HFPD_REGISTER_SCENE_KIND(
    Consolidation,
    1,
    "consolidation",
    "the PD skeleton and the pore fluid coupled both ways (Biot), solved "
    "monolithically (u-p, theta scheme, paper Sect. 3.4.1); no bonds break.",
    nullptr)
} // namespace hfpd
