// hfpd: the fixed-stress split's access to a step of the Darcy flow
// (Kim, Tchelepi and Juanes 2011), for FlowSolidCoupling.
//
// Each element's storage in the flow matrix gets beta = alpha^2 / K_dr
// (alpha the element's volumetric Biot coefficient, per zone:
// BiotCouplingMatrix), and the right-hand side beta M p^k, p^k the iterate. At
// a converged iteration (p^{k+1} = p^k) the beta terms cancel; the balance
// leaves them out, so that an unconverged iteration shows up as a balance
// error.
//
// Between the iterations of a step only the right-hand side's beta M p^k
// and skeleton terms change, so a whole step per iteration would redo the
// constraints, the assembly loop and the balance for nothing (259 of the
// flow's 621 s in a whole Ex. 5 run at the paper's resolution), and its CG
// would start from p^n. Instead, once per step begin() takes p^n, makes the
// constraints of t + dt, assembles the matrix if due and with it
// M_beta = sum over the cells of beta M_cell, and the right-hand side
// without beta M p^k; per iteration solve_iterate(); at the end of the step
// complete(), for the balance of the final state.
#ifndef hfpd_fixed_stress_flow_step_h
#define hfpd_fixed_stress_flow_step_h

#include <hfpd/flow/darcy_flow.h>

namespace hfpd
{
  template <int dim>
  class FixedStressFlowStep
  {
  public:
    using StepReport = typename DarcyFlow<dim>::StepReport;

    /// @p compliance: beta per unit alpha^2, 1/K_dr; 0 switches the split
    /// off. The flow's matrix is rebuilt at its next step. With the split
    /// comes the pressure stabilisation if 'Flow/Pressure stabilisation'
    /// asks for it (not under 'automatic'): the iteration converges to the
    /// implicit u-p step, which has the undrained limit's checkerboard as
    /// the monolithic one has; without the split (the paper's staggered
    /// scheme) the flow stays the paper's.
    FixedStressFlowStep(DarcyFlow<dim> &flow, const double compliance)
      : flow(flow)
    {
      flow.set_fixed_stress_compliance(compliance);
      if (compliance > 0)
        flow.enable_pressure_stabilisation(false);
    }

    /// Add crack_share @p compliance to the fixed-stress storage of every
    /// element
    /// (the crack's share, FluidDrivenParameters::crack_compliance).
    void
    set_crack_compliance(const double compliance)
    {
      flow.set_fixed_stress_crack_compliance(compliance);
    }

    /// The stabilised single pass: DarcyFlow::advance() with the
    /// fixed-stress term beta M p^k of @p iterate (ghosted).
    StepReport
    single_pass(const double                           time,
                const double                           dt,
                const DamagePermeabilityCoupling<dim> &coupling,
                const bool                             properties_changed,
                const TrilinosWrappers::MPI::Vector   &skeleton_change,
                const TrilinosWrappers::MPI::Vector   &iterate)
    {
      return flow.advance_with_iterate(
        time, dt, coupling, properties_changed, &skeleton_change, &iterate);
    }

    /// Begin the step from @p time to @p time + @p dt (see above).
    void
    begin(const double                           time,
          const double                           dt,
          const DamagePermeabilityCoupling<dim> &coupling,
          const bool                             properties_changed)
    {
      flow.begin_coupled_step(time, dt, coupling, properties_changed);
    }

    /// One flow solve of the step begun,
    /// (S + beta + theta dt H) p = rhs + beta M p^k - skeleton_change, with
    /// p^k the ghosted @p iterate and @p skeleton_change (owned)
    /// Q^T (u^k - u^n). The CG starts from p^k; the flow's pressure() is the
    /// result, checked to be finite. Returns the CG iterations. Throws
    /// NumericalError if the solver fails.
    unsigned int
    solve_iterate(const TrilinosWrappers::MPI::Vector &iterate,
                  const TrilinosWrappers::MPI::Vector &skeleton_change)
    {
      return flow.solve_coupled_iterate(iterate, skeleton_change);
    }

    /// Take the relaxed iterate @p p (owned entries; the ghosts are filled
    /// here) as the flow's pressure.
    void
    relax_to(const TrilinosWrappers::MPI::Vector &p)
    {
      flow.solution = p;
    }

    /// End the step with the flow's pressure(): check it and compute the
    /// balance, with @p skeleton_change (owned) Q^T (u^{n+1} - u^n).
    StepReport
    complete(const double                           time,
             const double                           dt,
             const DamagePermeabilityCoupling<dim> &coupling,
             const TrilinosWrappers::MPI::Vector   &skeleton_change)
    {
      return flow.complete_step(
        flow.pressure(), time, dt, coupling, &skeleton_change);
    }

  private:
    DarcyFlow<dim> &flow;
  };
} // namespace hfpd

#endif
