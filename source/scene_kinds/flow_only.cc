// @sect3{The flow-only scene kind}
//
// Darcy flow in a skeleton that does not move: the theta scheme of
// Eq. 3.3.2 each step. Cracks enter only through the damage of the PD
// nodes, which the driver builds when the scene has cracks; no solid is
// solved, and the element properties stay those of the start.
#include <hfpd/scene_kinds/scene_kind.h>

#include <iomanip>

namespace hfpd
{
  namespace
  {
    template <int dim>
    class FlowOnly : public SceneKind<dim>
    {
    public:
      FlowOnly(const Parameters &prm)
        : prm(prm)
      {}

      bool
      needs_solid() const override
      {
        return false;
      }

      void
      setup(SceneFields<dim> &f) override
      {
        fields = &f;
      }

      std::vector<std::string>
      statistics_columns() const override
      {
        return {};
      }

      std::vector<std::pair<std::string, double>>
      step_columns(const double) override
      {
        return {};
      }

      StepResult<dim>
      advance(const double time,
              const double dt,
              const unsigned int,
              const bool properties_changed) override
      {
        TimerOutput::Scope t(fields->timer, "flow step (assembly and solve)");
        StepResult<dim>    result;
        result.flow =
          fields->flow.advance(time, dt, fields->coupling, properties_changed);
        return result;
      }

      bool
      updates_properties() const override
      {
        return false;
      }

      void
      print_progress(ConditionalOStream    &out,
                     const unsigned int     step,
                     const double           time,
                     const StepResult<dim> &result) const override
      {
        const double end = prm.time.end_time;
        out << "step " << std::setw(6) << step << "  t = " << std::scientific
            << std::setprecision(4) << time << " s  " << std::fixed
            << std::setprecision(1) << std::setw(5)
            << (end > 0 ? 100. * time / end : 100.) << " %  CG "
            << result.flow.linear_iterations << std::endl;
      }

    private:
      const Parameters &prm;
      SceneFields<dim> *fields = nullptr;
    };
  } // namespace

  HFPD_REGISTER_SCENE_KIND(
    FlowOnly,
    0,
    "flow only",
    "Darcy flow of the pore fluid in a fixed (possibly cracked) skeleton; "
    "cracks enter through PD damage.",
    nullptr)
} // namespace hfpd
