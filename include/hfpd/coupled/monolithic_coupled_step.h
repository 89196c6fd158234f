// hfpd: one step of the monolithic u-p scheme (paper Sect. 3.4.1, Eq.
// 3.2.2), no inertia, for consolidation and, with bond breaking, for
// fluid-driven fracture ('Fluid driven/Coupling scheme = monolithic'):
//   K u^{n+1} - Q_PD p^{n+1} = f^{n+1}                       (solid)
//   Q^T (u^{n+1} - u^n) + (S + theta dt H) p^{n+1}
//     = (S - (1 - theta) dt H) p^n + dt f_w^{n+theta}         (fluid)
// K is the linearised OSB tangent, Q_PD p the PD pore-pressure force
// (Eq. 3.1.12 with erratum E3), Q the FE coupling matrix of Eq. 3.1.2. The
// paper's first row, theta (K u - Q_PD p)^{n+1} + (1 - theta)(K u -
// Q_PD p)^n = f^{n+theta}, is the same equation once the state at t_n is
// in equilibrium and f is linear over the step; the scheme starts from the
// undrained equilibrium (a step with dt = 0), so it always is.
//
// With 'Solid/Pore pressure force' = finite element, Q p replaces Q_PD p:
// the coupling is then work-conjugate (Q in both rows), the undrained
// system [K, -Q; Q^T, S] is well posed, and no boundary effect of the
// truncated PD families enters the pore force (doc/verification.md, Ex. 1).
// With 'peridynamic dilatation' Q and Q^T come from the PD families
// (PeridynamicVolumeCoupling): the fluid row measures the skeleton's volume
// by a PD dilatation exact for linear fields, and the force is its
// transpose, the paper's Q_PD where the families are whole: work-conjugate
// again.
//
// The step is solved for the increments from a trial state (u^n with the
// new prescribed values, p^n with the new prescribed pressures):
//   [ K    -G ] [du]   [ r_u ]        G = dF_p/dp (= Q_PD),
//   [ Q^T   A ] [dp] = [ r_p ],       A = S + theta dt H,
// with r_u the solid residual (QuasiStaticSolver::residual) and r_p that of
// the fluid row. The iteration continues until both residuals are below
// 'Solid/Residual tolerance' relative to their loads. For a given set of
// bonds the system is linear, and one solve with current factors reaches
// round-off, unless 'Solid/Broken bond pressure = larger end' makes the
// pore force on broken bonds piecewise linear (max(p_i, p_j)).
//
// The unknowns are interleaved per node, (dim + 1) g + c (c < dim the
// displacement components, c = dim the pressure), so each rank owns one
// contiguous range. With a conjugate pore force (finite element or
// peridynamic dilatation) the system is symmetric once the fluid rows are
// scaled by -step_scale (K is the Hessian of the PD energy, and Q appears
// in both rows); it is factorised as LDL^T by MUMPS (SparseDirectMumps).
// With the paper's PD pore force (Q_PD is not Q) it is not symmetric, and
// MUMPS factorises it as LU. Either way
// the factorisation is kept while dt stays the same: when only the
// permeability or the bonds changed, the old factors solve the new system
// as a chord iteration (each solve a step of the fixed-point iteration
// x += J_old^{-1} r(x), r from the current matrices), and they are rebuilt
// once a solve cuts the residual by less than 'reuse_reduction' (that solve
// is undone) or contracts too slowly to reach the tolerance within 'Solid/
// Maximum Newton iterations'.
#ifndef hfpd_monolithic_coupled_step_h
#define hfpd_monolithic_coupled_step_h

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/flow/biot_coupling_matrix.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/flow/monolithic_flow_step.h>
#include <hfpd/linear_algebra/sparse_direct_mumps.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include <string>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class MonolithicCoupledStep
  {
  public:
    /// What the step does besides consolidation's u-p solve.
    struct Options
    {
      /// Break bonds on converged states until none breaks.
      bool breaks_bonds = false;
      /// 'Flow/Pressure stabilisation = automatic' switches it on.
      bool stabilise_automatically = true;
      /// The scene kind, for the messages.
      std::string name = "consolidation";
    };

    MonolithicCoupledStep(DarcyFlow<dim>         &flow,
                          QuasiStaticSolver<dim> &solid,
                          const Parameters       &prm,
                          const Options          &options = Options());

    struct Report
    {
      unsigned int            iterations     = 0; // solves of the block system
      double                  residual_u     = 0; // |r_u|/|load| at the end
      double                  residual_p     = 0; // |r_p|/|rhs| at the end
      unsigned int            factorisations = 0;
      types::global_dof_index bonds_broken   = 0;
      unsigned int            cascade_rounds = 0;
      bool                    cascade_capped = false;
      typename DarcyFlow<dim>::StepReport flow;
    };

    /// Advance from @p time to @p time + @p dt (dt = 0: the undrained
    /// response to the loads of @p time). Throws NumericalError naming
    /// @p step when the iteration does not converge or the state is not
    /// finite.
    Report
    advance(const double                           time,
            const double                           dt,
            const DamagePermeabilityCoupling<dim> &coupling,
            const bool                             properties_changed,
            const unsigned int                     step);

    /// Its Q (for the checkpoint of its accounted content).
    BiotCouplingMatrix<dim> &
    biot_matrix()
    {
      return biot;
    }

    /// The size of the u-p system, whether it is factorised as LDL^T
    /// (a conjugate pore force on an all-PD solid; the splice of a hybrid
    /// one is not symmetric) or LU, and the factors' entries.
    types::global_dof_index
    n_unknowns() const
    {
      return owned.size();
    }
    bool
    is_symmetric() const
    {
      return conjugate_pore_force &&
             !solid.peridynamic_solid().has_finite_element_nodes();
    }
    long long
    factor_entries() const
    {
      return direct.factor_entries();
    }

  private:
    /// On a graded mesh: whether the unknowns at the hanging vertices'
    /// parents are prescribed (a frozen displacement, a prescribed
    /// pressure), for assemble_jacobian(); empty on a uniform mesh.
    struct ParentUnknowns
    {
      IndexSet                      needed;
      TrilinosWrappers::MPI::Vector flags; // ghosted on needed: 1 prescribed
      bool
      prescribed(const types::global_dof_index index) const
      {
        return flags.size() > 0 && flags[index] != 0;
      }
    };
    ParentUnknowns
    prescribed_parents() const;
    void
    assemble_jacobian();
    /// Assemble and factorise the Jacobian at the current state.
    void
    factorise(const double dt, Report &report);
    /// What one step's solves share: its start and length, its number (for
    /// the messages) and the displacement at its start.
    struct Step
    {
      double              time, dt;
      unsigned int        number;
      std::vector<double> u_old;
    };
    /// Solves of the u-p system from the trial state (displacement() with
    /// the prescribed values, @p p) until both residuals hold; @p volume
    /// gets Q^T (u - u_old).
    void
    iterate(const Step                    &step,
            TrilinosWrappers::MPI::Vector &p,
            TrilinosWrappers::MPI::Vector &volume,
            Report                        &report);
    /// A force plate: the plate's displacement with R(U) = P(t + dt).
    void
    balance_force_plate(const Step                    &step,
                        TrilinosWrappers::MPI::Vector &p,
                        TrilinosWrappers::MPI::Vector &volume,
                        Report                        &report);
    /// 'Solid/Pore pressure force' = peridynamic dilatation: Q and Q^T
    /// from the PD families, once.
    void
    assemble_dilatation_coupling();
    /// Q p at the owned nodes' components (dim per node) with a conjugate
    /// pore force; empty with the paper's PD one (a load of the solid).
    std::vector<double>
    pore_force_at_nodes(const TrilinosWrappers::MPI::Vector &p);
    types::global_dof_index
    block_index(const types::global_dof_index node, const unsigned int c) const
    {
      return (dim + 1) * node + c;
    }

    DarcyFlow<dim>         &flow;
    const Options           options;
    MonolithicFlowStep<dim> flow_step;
    QuasiStaticSolver<dim> &solid;
    const Parameters       &prm;
    BiotCouplingMatrix<dim> biot;
    /// 'Solid/Pore pressure force' = finite element or peridynamic
    /// dilatation: Q p, with Q^T in the fluid row, instead of the PD
    /// pore-pressure state (Q from the PD families with the latter).
    const bool conjugate_pore_force;
    /// Those of the PD pore-pressure state: none with a conjugate force.
    const typename QuasiStaticSolver<dim>::BiotCoefficients
             pore_force_coefficients;
    IndexSet owned;
    /// This rank's rows of the Jacobian (the lower triangle when it is
    /// symmetric), and their factorisation.
    SparseDirectMumps::Entries jacobian;
    SparseDirectMumps          direct;
    /// The solid rows are divided by this typical tangent diagonal, so that
    /// both halves of the system have entries of order one.
    double solid_row_scale = 1;
    bool   biot_assembled  = false;
    /// The fluid content this step's Biot coefficients add at u^n beyond
    /// the content accounted (BiotCouplingMatrix::content_jump; 'Crack
    /// volume coupling = cut cells'): a constant of the step's fluid row.
    /// Empty in the other choices.
    TrilinosWrappers::MPI::Vector content_jump;
    /// No factors (or for another dt): factorise before the next solve.
    bool jacobian_current = false;
    /// The factors are of an older system (permeability or bonds changed):
    /// a chord iteration, refactorised when it contracts too slowly.
    bool         jacobian_stale    = false;
    unsigned int jacobian_revision = 0; // the tangent it was assembled for
    double       jacobian_dt       = -1;
    /// A solve with stale factors must cut the residual by this much.
    static constexpr double reuse_reduction = 0.5;
    /// dR/dU of a force plate from the last step's two solves (0: none).
    double plate_stiffness = 0;
  };
} // namespace hfpd

#endif
