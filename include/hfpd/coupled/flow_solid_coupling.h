// hfpd: one coupled step of the flow and the solid for fluid-driven fracture
// ('Fluid driven/Coupling scheme': the paper's staggered step, a stabilised
// single pass, the fixed-stress iteration, or the monolithic u-p step of
// MonolithicCoupledStep with bond breaking). The paper's staggered step
// (Sect. 3.4.3 and its flow chart, Fig. 3) is:
//
//   1. the pressure, implicitly, with the skeleton's volume change of the
//      previous step on the right-hand side (Eq. 3.4.5 in hfpd's sign
//      convention, S dp/dt + Q^T du/dt + H p = f):
//        (S + theta dt H) p^{n+1} = (S - (1 - theta) dt H) p^n
//                                   + dt f^{n+theta} - Q^T (u^n - u^{n-1});
//   2. the quasi-static PD solid under the new pore pressure (the PD pore
//      force of Eq. 1.17 on all bonds), breaking bonds until none breaks.
//
// 'Fluid driven/Coupling scheme = staggered' is exactly this, once per
// step. It amplifies a pressure error by about -tau = -alpha^2/(S K_dr)
// per step where diffusion is slow, so it diverges for tau > 1 (the
// paper's Ex. 5 rock has tau = 3.6). 'fixed stress' (the default) iterates
// steps 1 and 2 within the step, with u^k for u^n and the fixed-stress
// storage beta = alpha^2/K_dr in the flow matrix (DarcyFlow), until the
// pressure stops changing: the converged step is the implicit coupled
// step, and the iteration contracts for any tau (Mikelic and Wheeler
// 2013). 'stabilised staggered' keeps the paper's single pass and adds
// beta (dp^{n+1} - dp^n) to the flow row: an error then decays by
// (beta - b)/(S + beta) per step, b in [alpha^2/(lambda + 2 mu), beta]
// the skeleton's true response, and the beta terms telescope, so the
// fluid balance stays exact over the run up to beta dp^N. K_dr is the
// drained bulk modulus of plane strain (lambda + mu), or of 3D
// (lambda + 2 mu/3). doc/theory_fluid_driven.md section 8.
//
// Step 3 of the chart (damage, zones, aperture and permeability for the
// next step) belongs to the scene driver, which owns those fields. Q is
// reassembled whenever the element Biot coefficients changed (1 in the
// fracture zone, so that the crack's opening takes up fluid, or 0 there as
// the paper has it after Eq. 3.1.9: 'Fracture flow/Crack volume coupling').
#ifndef hfpd_flow_solid_coupling_h
#define hfpd_flow_solid_coupling_h

#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupled/anderson_acceleration.h>
#include <hfpd/coupled/monolithic_coupled_step.h>
#include <hfpd/flow/biot_coupling_matrix.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/flow/fixed_stress_flow_step.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class FlowSolidCoupling
  {
  public:
    FlowSolidCoupling(DarcyFlow<dim>         &flow,
                      QuasiStaticSolver<dim> &solid,
                      const Parameters       &prm);

    struct Report
    {
      typename DarcyFlow<dim>::StepReport     flow;
      typename QuasiStaticSolver<dim>::Report solid; // summed over iterations
      unsigned int                            coupling_iterations = 0;
      double                                  pressure_change     = 0;
    };

    /// Write or read the previous step's u and p (the extrapolation's).
    void
    serialize(Checkpoint<dim> &checkpoint);

    /// Steps 1 and 2 from @p time to @p time + @p dt. Throws NumericalError
    /// (from either solver, or a fixed-stress iteration that does not
    /// converge); the driver adds the step and the time.
    Report
    advance(const double                           time,
            const double                           dt,
            const DamagePermeabilityCoupling<dim> &coupling,
            const bool                             properties_changed,
            const unsigned int                     step);

    /// The crack's share of the fixed-stress storage, crack_share @p compliance
    /// per element, from the next step on ('fixed stress' only).
    void
    set_crack_compliance(const double compliance)
    {
      fixed_stress.set_crack_compliance(compliance);
    }

    /// alpha^2/K_dr per unit alpha^2: the fixed-stress compliance 1/K_dr.
    static double
    drained_compliance(const Parameters &prm);

  private:
    /// Solve the solid under the current pressure and add its counts to
    /// @p report: with the cascade if @p breaking, else without breaking,
    /// inexactly for a @p reduction > 0 (QuasiStaticSolver).
    void
    solve_solid(const double       time,
                const unsigned int step,
                Report            &report,
                const double       reduction = 0,
                const bool         breaking  = true);

    /// 2 p^n - p^{n-1} (ghosted like @p p_n), for the stabilised pass and
    /// the extrapolated start of the fixed-stress iteration.
    TrilinosWrappers::MPI::Vector
    extrapolated_pressure(const TrilinosWrappers::MPI::Vector &p_n) const;

    /// Set the solid's u to 2 u^n - u^{n-1} where not frozen.
    void
    extrapolate_displacement(const std::vector<double> &u_n);

    DarcyFlow<dim>          &flow;
    QuasiStaticSolver<dim>  &solid;
    const Parameters        &prm;
    FixedStressFlowStep<dim> fixed_stress;
    /// 'Coupling acceleration = anderson'; null for Aitken's.
    std::unique_ptr<AndersonAcceleration> anderson;
    /// 'monolithic': the whole step.
    std::unique_ptr<MonolithicCoupledStep<dim>> monolithic;
    BiotCouplingMatrix<dim>                     biot;
    bool                                        biot_assembled = false;
    std::vector<double>           u_previous; // u^{n-1}, dim per local node
    TrilinosWrappers::MPI::Vector p_previous; // p^{n-1} (ghosted)
    TrilinosWrappers::MPI::Vector du, volume;
    /// The fluid content this step's Biot coefficients add at the
    /// skeleton's displacement at its start beyond the content accounted
    /// (BiotCouplingMatrix::content_jump; 'Crack volume coupling = cut
    /// cells'), part of every volume change of the step; zero when they
    /// did not change.
    TrilinosWrappers::MPI::Vector content_jump;
    bool broke_last_step = false; // no extrapolation across a jump
  };
} // namespace hfpd

#endif
