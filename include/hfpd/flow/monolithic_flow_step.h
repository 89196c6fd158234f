// hfpd: a monolithic scheme's access to a step of the Darcy flow, for
// MonolithicCoupledStep: assemble the flow's part of the step,
// (S + theta dt H) p^{n+1} = rhs with the constraints of t + dt and both
// sides divided by scale(); then the caller solves the coupled system with
// its own coupling terms; then complete() with the solution. The flow's
// matrix and right-hand side hold the pressure stabilisation ('Flow/Pressure
// stabilisation'), which the equal-order u-p system needs in the undrained
// limit.
#ifndef hfpd_monolithic_flow_step_h
#define hfpd_monolithic_flow_step_h

#include <hfpd/flow/darcy_flow.h>

namespace hfpd
{
  template <int dim>
  class MonolithicFlowStep
  {
  public:
    using StepReport = typename DarcyFlow<dim>::StepReport;

    /// With @p stabilise_automatically, 'Flow/Pressure stabilisation =
    /// automatic' switches the stabilisation on: consolidation's undrained
    /// step (dt = 0) is the undrained limit itself.
    explicit MonolithicFlowStep(DarcyFlow<dim> &flow,
                                const bool      stabilise_automatically = true)
      : flow(flow)
    {
      flow.enable_pressure_stabilisation(stabilise_automatically);
    }

    /// Assemble the step from @p time to @p time + @p dt. Returns whether
    /// the matrix was rebuilt (only if @p properties_changed or dt changed).
    bool
    assemble(const double                           time,
             const double                           dt,
             const DamagePermeabilityCoupling<dim> &coupling,
             const bool                             properties_changed)
    {
      return flow.assemble_step(time, dt, coupling, properties_changed);
    }

    const TrilinosWrappers::SparseMatrix &
    matrix() const
    {
      return flow.system_matrix;
    }
    const TrilinosWrappers::MPI::Vector &
    rhs() const
    {
      return flow.system_rhs;
    }
    /// The factor both sides of the assembled step were divided by.
    double
    scale() const
    {
      return flow.matrix_scale;
    }
    /// Constraints (prescribed pressures) of the assembled step.
    const AffineConstraints<double> &
    constraints() const
    {
      return flow.constraints;
    }
    /// The hanging-node constraints alone (empty on a uniform mesh; on the
    /// locally relevant DoFs).
    const AffineConstraints<double> &
    hanging_constraints() const
    {
      return flow.hanging;
    }
    /// The pressure at the start of the assembled step (ghosted).
    const TrilinosWrappers::MPI::Vector &
    old_pressure() const
    {
      return flow.old_solution;
    }

    /// Take @p p (owned entries, satisfying the constraints) as p^{n+1}:
    /// check it and compute the balance. @p skeleton_change (owned):
    /// Q^T (u^{n+1} - u^n), the volume the skeleton's deformation took up at
    /// each DoF, which enters the balance.
    StepReport
    complete(const TrilinosWrappers::MPI::Vector   &p,
             const double                           time,
             const double                           dt,
             const DamagePermeabilityCoupling<dim> &coupling,
             const TrilinosWrappers::MPI::Vector   &skeleton_change)
    {
      return flow.complete_step(p, time, dt, coupling, &skeleton_change);
    }

  private:
    DarcyFlow<dim> &flow;
  };
} // namespace hfpd

#endif
