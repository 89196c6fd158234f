// hfpd: Darcy flow of the pore fluid on Q1 elements (paper Sect. 3.1, 3.3).
//
// Sign convention (paper erratum E10): the fluid mass balance is
//   S dp/dt + H p = f,
// with f the volume of fluid *entering* the domain per unit time (point
// sources with positive rate, inflow through flux boundaries). Injection
// therefore raises p. The theta scheme of Eq. 3.3.2 in this convention is
//   (S + theta dt H) p^{n+1} = (S - (1 - theta) dt H) p^n
//                              + dt (theta f^{n+1} + (1 - theta) f^n).
#ifndef hfpd_darcy_flow_h
#define hfpd_darcy_flow_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/linear_algebra/hanging_node_condensation.h>
#include <hfpd/output/checkpoint.h>
#include <hfpd/parameters.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene.h>

#include <map>
#include <memory>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class FixedStressFlowStep;
  template <int dim>
  class MonolithicFlowStep;

  template <int dim>
  class DarcyFlow
  {
  public:
    DarcyFlow(const Scene<dim>                                &scene,
              const Parameters                                &prm,
              const parallel::distributed::Triangulation<dim> &tria);

    /// Distribute DoFs, build the sparsity pattern and vectors, locate the
    /// point sources.
    void
    setup();

    /// What one step did, for statistics.csv.
    struct StepReport
    {
      unsigned int linear_iterations = 0;
      double       injected          = 0; // sources + flux sides, this step
      double       boundary_inflow   = 0; // through pressure sides
      double       stored_change     = 0; // int s (p^{n+1} - p^n)
      double       balance_residual  = 0; // sum of free-row residuals
      double       skeleton_change   = 0; // int alpha div(u^{n+1} - u^n)
      /// Through pressure sides by the pressure stabilisation's term (its
      /// rows sum to zero: what it takes from the free rows, it passes to
      /// the constrained ones), not in boundary_inflow.
      double stabilisation_inflow = 0;
    };

    /// Advance the pressure from @p time to @p time + @p dt with the element
    /// properties of @p coupling. The matrix and its preconditioner are
    /// rebuilt only if @p properties_changed or dt changed. Throws
    /// NumericalError if the solver fails or the solution is not finite.
    ///
    /// @p skeleton_change (owned entries, or null): the volume the skeleton
    /// took up over the step at each DoF, moved to the right-hand side,
    /// (S + theta dt H) p^{n+1} = ... - skeleton_change. The staggered
    /// scheme passes the lagged Q^T (u^n - u^{n-1}) (paper Eq. 3.4.5 in
    /// this sign convention); it enters the balance too.
    ///
    /// The coupled schemes reach a step through the protocols of their own,
    /// FixedStressFlowStep and MonolithicFlowStep.
    StepReport
    advance(const double                           time,
            const double                           dt,
            const DamagePermeabilityCoupling<dim> &coupling,
            const bool                             properties_changed,
            const TrilinosWrappers::MPI::Vector   *skeleton_change = nullptr)
    {
      return advance_with_iterate(
        time, dt, coupling, properties_changed, skeleton_change, nullptr);
    }

    /// 'pressure driven' scenes: from the next step on, the pressure at
    /// these (locally relevant) DoFs is the scene's crack pressure at the
    /// end of the step. The matrix is rebuilt when the set changes.
    void
    set_crack_nodes(std::vector<types::global_dof_index> dofs);

    /// Time the parts of a step (assembly, preconditioner set-up, solve,
    /// balance) in @p timer's sections "flow: ...".
    void
    attach_timer(TimerOutput &t)
    {
      timer = &t;
    }

    /// int s p dOmega with the current properties.
    double
    stored_volume(const DamagePermeabilityCoupling<dim> &coupling) const;

    const DoFHandler<dim> &
    dof_handler() const
    {
      return dofs;
    }

    /// Write or read the pressure of the last step and of the one before.
    void
    serialize(Checkpoint<dim> &checkpoint);

    /// Ghosted pressure at the last completed step.
    const TrilinosWrappers::MPI::Vector &
    pressure() const
    {
      return solution;
    }

    const IndexSet &
    locally_relevant_dofs() const
    {
      return relevant;
    }

  private:
    // The coupled schemes' protocols, each behind its own class.
    friend class FixedStressFlowStep<dim>;
    friend class MonolithicFlowStep<dim>;

    // The protocols' steps, documented in FixedStressFlowStep and
    // MonolithicFlowStep, which call them.
    StepReport
    advance_with_iterate(
      const double                           time,
      const double                           dt,
      const DamagePermeabilityCoupling<dim> &coupling,
      const bool                             properties_changed,
      const TrilinosWrappers::MPI::Vector   *skeleton_change,
      const TrilinosWrappers::MPI::Vector   *fixed_stress_iterate);
    void
    set_fixed_stress_compliance(const double compliance);
    /// The fixed-stress storage's crack share, crack_share @p compliance
    /// per element (ElementProperties::crack_share) (FixedStressFlowStep); the
    /// matrix is rebuilt at the next step if it changed.
    void
    set_fixed_stress_crack_compliance(const double compliance);
    /// Switch on the pressure stabilisation that 'Flow/Pressure
    /// stabilisation' names, for the coupled schemes only, where the u-p
    /// system needs it; @p automatically: whether 'automatic' means on for
    /// the caller.
    void
    enable_pressure_stabilisation(const bool automatically);
    void
    begin_coupled_step(const double                           time,
                       const double                           dt,
                       const DamagePermeabilityCoupling<dim> &coupling,
                       const bool properties_changed);
    unsigned int
    solve_coupled_iterate(
      const TrilinosWrappers::MPI::Vector &fixed_stress_iterate,
      const TrilinosWrappers::MPI::Vector &skeleton_change);
    bool
    assemble_step(const double                           time,
                  const double                           dt,
                  const DamagePermeabilityCoupling<dim> &coupling,
                  const bool                             properties_changed);
    StepReport
    complete_step(const TrilinosWrappers::MPI::Vector   &p,
                  const double                           time,
                  const double                           dt,
                  const DamagePermeabilityCoupling<dim> &coupling,
                  const TrilinosWrappers::MPI::Vector   *skeleton_change);

    void
    make_constraints(const double time);
    /// The fixed-stress terms of an assembly besides beta M in the matrix:
    /// + beta M p^k on the right-hand side with p^k = *iterate (ghosted;
    /// null: without the term), and M_beta (fixed_stress_mass) with the
    /// matrix if mass.
    struct FixedStressTerms
    {
      const TrilinosWrappers::MPI::Vector *iterate = nullptr;
      bool                                 mass    = false;
    };
    /// assemble_step() with the choice of @p terms.
    bool
    prepare_step(const double                           time,
                 const double                           dt,
                 const DamagePermeabilityCoupling<dim> &coupling,
                 const bool                             properties_changed,
                 const FixedStressTerms                &terms);
    void
    assemble(const double                           time,
             const double                           dt,
             const DamagePermeabilityCoupling<dim> &coupling,
             const bool                             with_matrix,
             const FixedStressTerms                &terms);
    /// The fixed-stress storage beta of an element (0 without the split).
    double
    fixed_stress_storage(const ElementProperties &element) const;
    /// The stabilisation's coefficient beta_s of @p cell (0 without it):
    /// the factor of the unit Laplacian in the fluid row.
    double
    stabilisation_coefficient(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const ElementProperties                              &element) const;
    /// Solve the assembled system from @p initial_guess (ghosted or owned)
    /// into solution; returns the CG iterations.
    unsigned int
    solve(const TrilinosWrappers::MPI::Vector &initial_guess);
    /// solve(), with a NumericalError naming @p time if it does not
    /// converge.
    unsigned int
    solve_step(const TrilinosWrappers::MPI::Vector &initial_guess,
               const double                         time);
    StepReport
    balance(const double                           time,
            const double                           dt,
            const DamagePermeabilityCoupling<dim> &coupling,
            const TrilinosWrappers::MPI::Vector   *skeleton_change) const;
    void
    check_finite(const double time) const;
    /// dt-weighted inflow through the flux sides of @p cell, added to @p local.
    void
    add_boundary_inflow(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const double                                          time,
      const double                                          dt,
      FEFaceValues<dim>                                    &face_values,
      Vector<double>                                       &local) const;
    /// dt-weighted volume injected by source @p source over the step.
    double
    source_volume(const unsigned int source,
                  const double       time,
                  const double       dt) const;

    const Scene<dim>         &scene;
    const Parameters         &prm;
    MPI_Comm                  comm;
    FE_Q<dim>                 fe;
    DoFHandler<dim>           dofs;
    IndexSet                  owned, relevant;
    AffineConstraints<double> constraints;

    TrilinosWrappers::SparseMatrix                     system_matrix;
    TrilinosWrappers::MPI::Vector                      system_rhs;
    TrilinosWrappers::MPI::Vector                      solution;     // ghosted
    TrilinosWrappers::MPI::Vector                      old_solution; // ghosted
    std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
    std::unique_ptr<TrilinosWrappers::SolverDirect>    direct;
    /// The direct solver keeps a reference to its control for every later
    /// solve, so the control lives as long as the solver.
    SolverControl                        direct_control;
    std::vector<types::global_dof_index> crack_nodes;
    bool                                 crack_nodes_changed           = false;
    double                               matrix_dt                     = -1;
    double                               matrix_scale                  = 1;
    double                               fixed_stress_compliance       = 0;
    double                               fixed_stress_crack_compliance = 0;
    /// beta_s per unit alpha^2 h^2, 1/(4 (lambda + 2 mu)); 0 switches the
    /// pressure stabilisation off.
    double stabilisation_compliance = 0;
    /// M_beta = sum over the cells of beta M_cell, divided by matrix_scale,
    /// on a pattern without the constraints (the free rows see p^k on the
    /// constrained DoFs too), for beta M p^k by one product per iteration.
    /// Assembled with the matrix by begin_coupled_step() only.
    TrilinosWrappers::SparseMatrix fixed_stress_mass;
    /// Whether fixed_stress_mass belongs to the current matrix.
    bool fixed_stress_mass_current = false;
    /// The right-hand side of begin_coupled_step() (without beta M p^k),
    /// divided by matrix_scale; owned scratch for p^k and the iterate's
    /// right-hand side terms.
    TrilinosWrappers::MPI::Vector coupled_rhs, iterate_owned, fixed_stress_rhs;
    double                        coupled_step_end = 0; // its time + dt
    TimerOutput                  *timer            = nullptr;

    /// The unit-coefficient element matrices of the cells of one level:
    /// hfpd's cells are squares (cubes) of the box's axes, so all cells of
    /// a level are translates of each other.
    struct CellMatrices
    {
      FullMatrix<double>  mass, stiffness; // mass lumped if asked for
      std::vector<double> lumped_mass;     // row sums of the consistent mass
    };
    std::map<unsigned int, CellMatrices> matrices_of_level;
    const CellMatrices &
    cell_matrices(
      const typename DoFHandler<dim>::active_cell_iterator &cell) const
    {
      return matrices_of_level.at(cell->level());
    }
    /// The hanging-node constraints alone (empty on a uniform mesh), to
    /// tell a hanging row's share of the balance to its parents, and the
    /// condensation of rows assembled without them (null when uniform).
    AffineConstraints<double>                hanging;
    std::unique_ptr<HangingNodeCondensation> hanging_rows;
    /// Add @p value of row @p dof to the balance's @p constrained (pressure
    /// sides) or @p free sum; a hanging row's value goes to its parents.
    void
                     add_to_balance(const types::global_dof_index dof,
                                    const double                  value,
                                    double                       &constrained,
                                    double                       &free) const;
    std::vector<int> cell_local_indices; // n_dofs_per_cell per owned cell

    /// Where the point sources act (their cells' DoFs and shape values).
    std::unique_ptr<PointEvaluator<dim>> source_points;
  };
} // namespace hfpd

#endif
