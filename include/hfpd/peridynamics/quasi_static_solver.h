// hfpd: the quasi-static equilibrium of the peridynamic solid under its
// boundary conditions, body force and pore pressure, with bond breaking.
#ifndef hfpd_quasi_static_solver_h
#define hfpd_quasi_static_solver_h

#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/output/checkpoint.h>
#include <hfpd/parameters.h>
#include <hfpd/peridynamics/osb_force_state.h>
#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/solid_boundary_conditions.h>

#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// What one Newton or ADR solve did.
  struct SolidSolveResult
  {
    unsigned int iterations        = 0;
    unsigned int linear_iterations = 0; // CG (Newton only)
    unsigned int multigrid_setups  = 0; // (Newton only)
    double       residual          = 0; // |r| at the end
  };

  /// The checks both solvers make each iteration: stop with NumericalError
  /// (naming @p solver, @p step and @p t) when the residual is not finite,
  /// or when @p result has used up @p max_iterations (entry @p entry)
  /// without reaching tolerance * scale.
  void
  check_solid_iteration(const std::string      &solver,
                        const SolidSolveResult &result,
                        const unsigned int      max_iterations,
                        const std::string      &entry,
                        const double            scale,
                        const double            tolerance,
                        const unsigned int      step,
                        const double            t);

  template <int dim>
  class NewtonAmgSolver;
  template <int dim>
  class HangingVertices;
  template <int dim>
  class AdrSolver;
  template <int dim>
  class PeridynamicZoneGrowth;

  /// Solves r(u) = F_int(u) + F_p + F_body + F_traction = 0 for the free
  /// displacement components, then breaks the bonds stretched beyond s_c
  /// and solves again until none breaks (the cascade). Residuals are nodal
  /// forces [N per unit thickness in 2D]; a solve has converged when
  /// |r| <= tolerance |r_0|, r_0 the residual of the prescribed values alone.
  ///
  /// Nodes that no longer reach a prescribed node through intact bonds
  /// (a fully detached node, or a free fragment) have no quasi-static
  /// equilibrium position: they are frozen where they are (their rows
  /// become identity rows) and counted, so that no solver sees a singular
  /// system.
  template <int dim>
  class QuasiStaticSolver
  {
  public:
    QuasiStaticSolver(PeridynamicSolid<dim> &solid, const Parameters &prm);
    ~QuasiStaticSolver();

    struct Report
    {
      unsigned int            solves            = 0; // one per cascade round
      unsigned int            iterations        = 0; // Newton or ADR, summed
      unsigned int            linear_iterations = 0; // CG, summed
      unsigned int            multigrid_setups  = 0; // Newton's, summed
      types::global_dof_index bonds_broken      = 0;
      types::global_dof_index frozen_nodes      = 0;
      bool                    cascade_capped    = false;
      double                  residual          = 0; // |r|/|r_0| at the end
    };

    using BiotCoefficients = typename OsbForceState<dim>::BiotCoefficients;

    /// Set the pore pressure from the Darcy solution (a ghosted Q1 vector
    /// whose DoF indices are the node indices) and the Biot coefficients
    /// of the PD pore-pressure force (all zero: none, as with the finite
    /// element pore force).
    void
    set_pore_pressure(const TrilinosWrappers::MPI::Vector &pressure,
                      const BiotCoefficients              &biot);

    /// Set the pore pressure directly (one value per owned node).
    void
    set_pore_pressure(const std::vector<double> &pressure_owned,
                      const BiotCoefficients    &biot = {});

    /// The PD pore force of the scene's rock: 'Material/Biot coefficient
    /// alpha' on intact bonds, 1 and 'Solid/Broken bond pressure' on broken
    /// ones.
    BiotCoefficients
    rock_biot_coefficients() const
    {
      return BiotCoefficients::rock(prm.material.biot_coefficient,
                                    prm.solid.broken_bond_pressure);
    }

    /// The pore pressure at the local nodes (halo filled) and the Biot
    /// coefficients, as last set.
    const std::vector<double> &
    pore_pressure_field() const
    {
      return pore_pressure;
    }
    const BiotCoefficients &
    biot_coefficients() const
    {
      return biot;
    }

    /// Equilibrium at time @p t with the cascade. Throws NumericalError if a
    /// solver fails, naming @p step and @p t.
    Report
    solve(const unsigned int step, const double t);

    /// Equilibrium at time @p t without breaking bonds; with a
    /// @p reduction > 0, one inexact Newton step (NewtonAmgSolver::solve()).
    Report
    solve_without_breaking(const unsigned int step,
                           const double       t,
                           const double       reduction = 0);

    /// What one round of the cascade changed.
    struct CascadeRound
    {
      types::global_dof_index bonds_broken   = 0;
      types::global_dof_index nodes_switched = 0; // finite element to PD
      bool
      changed() const
      {
        return bonds_broken > 0 || nodes_switched > 0;
      }
    };

    /// One round of the cascade on the current state: break the bonds over
    /// s_c, grow the PD zone ('Peridynamics/PD zone growth margin'), then
    /// update the forces, the tangent and the frozen nodes. The state needs
    /// another solve when the round changed() it.
    CascadeRound
    break_bonds();

    /// The finite element vertices that have become PD nodes so far, over
    /// all ranks.
    types::global_dof_index
    n_switched() const
    {
      return n_switched_nodes;
    }

    /// The growth of the PD zone (null when it does not grow).
    const PeridynamicZoneGrowth<dim> *
    zone_growth() const
    {
      return growth.get();
    }

    /// Counts the changes of the PD zone (starts at 0): the tangent's
    /// pattern changes with it.
    unsigned int
    zone_revision() const
    {
      return zone_revision_count;
    }

    /// Displacement of the local nodes (dim per node, halo filled).
    const std::vector<double> &
    displacement() const
    {
      return u;
    }

    /// Take the free components of the owned nodes from @p values (dim per
    /// local node; the frozen ones keep their prescribed or held values)
    /// and fill the halo: a coupled scheme's update or initial guess.
    void
    set_free_displacement(const std::vector<double> &values);

    /// Set the prescribed displacements of time @p t in displacement() and
    /// the loads that do not depend on u (pore pressure of the last
    /// set_pore_pressure(), body force, tractions). Returns the load to
    /// carry, |r| of the prescribed values alone (the solvers' scale).
    double
    update_loads(const double t);

    /// Whether a side is a 'rigid plate', and whether a force loads it.
    bool
    has_rigid_plate() const
    {
      return bcs.has_plate();
    }
    bool
    has_force_plate() const
    {
      return bcs.has_force_plate();
    }
    /// The plate's displacement U (positive into the body), its load P(t)
    /// (a force plate) and the reaction last measured.
    double
    plate_displacement() const
    {
      return bcs.plate_displacement();
    }
    double
    plate_load(const double t) const
    {
      return bcs.plate_load(t);
    }
    double
    plate_reaction() const
    {
      return last_plate_reaction;
    }
    /// Set the plate's displacement in displacement() (a coupled scheme
    /// that finds U itself: MonolithicCoupledStep).
    void
    set_plate_displacement(const double U);
    /// The force the plate exerts on the body at displacement(): minus the
    /// sum of the nodal forces F_int + F_ext (plus @p extra_force, dim per
    /// owned node, if given) along the normal into the body over the
    /// plate's components. Recorded as plate_reaction().
    double
    measure_plate_reaction(const std::vector<double> &extra_force = {});

    /// Residual at @p u_trial into @p r (dim per owned node, 0 at frozen
    /// components); returns |r| over all ranks.
    double
    residual(const std::vector<double> &u_trial, std::vector<double> &r) const;

    /// @p du = displacement() - @p u_old at the owned nodes, as a vector on
    /// the interleaved displacement DoFs dim g + d (g the node's index).
    void
    displacement_change(const std::vector<double>     &u_old,
                        TrilinosWrappers::MPI::Vector &du) const;

    /// @p u = displacement(), laid out as displacement_change()'s @p du.
    void
    whole_displacement(TrilinosWrappers::MPI::Vector &u) const;

    /// Frozen components (prescribed, or on a detached node), dim per local
    /// node.
    const std::vector<bool> &
    frozen() const
    {
      return is_frozen;
    }

    /// The components whose columns of the tangent are zero: the frozen
    /// ones but for the hanging vertices', whose values follow their
    /// parents (set_owned()), dim per local node.
    const std::vector<bool> &
    frozen_columns() const
    {
      return is_frozen_column;
    }

    /// After the owned entries of @p values (dim per local node) changed:
    /// interpolate the owned hanging vertices' from their parents (a graded
    /// mesh), then fill the halo entries from their owners. Collective.
    void
    set_owned(std::vector<double> &values) const;

    /// The equations of a graded mesh: each hanging vertex's row of the
    /// owned rows of @p r (dim per local node) added to its parents' rows,
    /// and zeroed. Nothing on a uniform mesh. Collective.
    void
    condense(std::vector<double> &r) const;

    /// The hanging vertices of a graded mesh (null on a uniform one).
    const HangingVertices<dim> *
    hanging_vertices() const
    {
      return hanging.get();
    }

    const OsbForceState<dim> &
    force_state() const
    {
      return forces;
    }
    const PeridynamicSolid<dim> &
    peridynamic_solid() const
    {
      return solid;
    }
    const Parameters &
    parameters() const
    {
      return prm;
    }
    double
    critical_stretch() const
    {
      return s_c;
    }

    /// Nodes frozen by the detach rule, over all ranks.
    types::global_dof_index
    n_frozen() const
    {
      return n_frozen_nodes;
    }

    /// Counts the changes of the tangent (bonds broke). A solver that
    /// keeps something built from the tangent (a preconditioner, a
    /// factorisation) keeps the revision it was built for and rebuilds when
    /// this differs; starts at 1, so that 0 means "never built".
    unsigned int
    tangent_revision() const
    {
      return tangent_revision_count;
    }

    /// Write or read the solid's state (with the bonds of its
    /// PeridynamicSolid): the PD zone, the displacement, the rigid plate.
    /// Loading rebuilds what follows from it (damage, detached nodes,
    /// forces), as after a breaking round. Collective.
    void
    serialize(Checkpoint<dim> &checkpoint);

    /// Time the solid's parts in @p timer's sections "solid: ..."; the
    /// coupled schemes time theirs in the same timer().
    void
    attach_timer(TimerOutput &t)
    {
      timer_output = &t;
    }
    /// The attached timer, or null.
    TimerOutput *
    timer() const
    {
      return timer_output;
    }

  private:
    TimerOutput *timer_output = nullptr;

    Report
    solve_once(const unsigned int step,
               const double       t,
               const double       reduction = 0);
    /// A force plate: the response w to a unit plate displacement with no
    /// other load (solved once per tangent revision), then u += dU w and
    /// U += dU with dU = (P - R)/k, k the reaction of w. The reaction is
    /// affine in U (the force is linear in u), so this is exact.
    void
    balance_force_plate(Report            &report,
                        const unsigned int step,
                        const double       t);
    /// Mark the components to freeze: prescribed ones and those of nodes
    /// cut off from every prescribed node.
    void
    update_frozen();

    PeridynamicSolid<dim>                      &solid;
    const Parameters                           &prm;
    OsbForceState<dim>                          forces;
    SolidBoundaryConditions<dim>                bcs;
    double                                      s_c;
    std::vector<double>                         u, pore_pressure, external;
    BiotCoefficients                            biot;
    std::vector<bool>                           is_frozen, is_frozen_column;
    std::unique_ptr<HangingVertices<dim>>       hanging;
    std::unique_ptr<PeridynamicZoneGrowth<dim>> growth;
    types::global_dof_index                     n_frozen_nodes         = 0;
    types::global_dof_index                     n_switched_nodes       = 0;
    unsigned int                                tangent_revision_count = 1;
    unsigned int                                zone_revision_count    = 0;
    /// The step and time of the last solve, which a zone growth that
    /// fails names.
    unsigned int last_step = 0;
    double       last_time = 0;
    /// The internal force at the last u residual() evaluated (bitwise the
    /// same u, and no bond broken since): a coupling iteration asks for the
    /// residual at the u the previous solve ended with, under a new pore
    /// pressure, which changes only the external part.
    mutable std::vector<double> cached_u, cached_force;
    mutable bool                cache_valid = false;
    /// The force plate's unit response and stiffness, and the tangent
    /// revision they were computed for (0: never).
    std::vector<double>                   plate_response;
    double                                plate_stiffness     = 0;
    unsigned int                          plate_revision      = 0;
    double                                last_plate_reaction = 0;
    std::unique_ptr<NewtonAmgSolver<dim>> newton;
    std::unique_ptr<AdrSolver<dim>>       adr;
  };

  /// Critical stretch from the fracture energy (erratum E1: the factor pi).
  double
  critical_stretch_from_fracture_energy(const int    dim,
                                        const double fracture_energy,
                                        const double youngs_modulus,
                                        const double horizon);
} // namespace hfpd

#endif
