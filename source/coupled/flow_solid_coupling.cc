#include <hfpd/coupled/flow_solid_coupling.h>
#include <hfpd/elastic_moduli.h>
#include <hfpd/errors.h>
#include <hfpd/timer_section.h>

#include <algorithm>
#include <sstream>

namespace hfpd
{
  namespace
  {
    // The vertex of the largest |d_i| over all ranks (d: a vector of the
    // owned pressure DoFs): where a stalled iteration is.
    template <int dim>
    Point<dim>
    largest_entry_at(const DoFHandler<dim>               &dofs,
                     const TrilinosWrappers::MPI::Vector &d,
                     const MPI_Comm                       comm)
    {
      double     largest = -1;
      Point<dim> where;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            {
              const auto i = cell->vertex_dof_index(v, 0);
              if (dofs.locally_owned_dofs().is_element(i) &&
                  std::abs(d[i]) > largest)
                {
                  largest = std::abs(d[i]);
                  where   = cell->vertex(v);
                }
            }
      const auto owner = Utilities::MPI::min_max_avg(largest, comm).max_index;
      return Utilities::MPI::broadcast(comm, where, owner);
    }
  } // namespace

  template <int dim>
  FlowSolidCoupling<dim>::FlowSolidCoupling(DarcyFlow<dim>         &flow,
                                            QuasiStaticSolver<dim> &solid,
                                            const Parameters       &prm)
    : flow(flow)
    , solid(solid)
    , prm(prm)
    , fixed_stress(flow,
                   prm.fluid_driven.coupling_scheme ==
                         CouplingScheme::staggered ||
                       prm.fluid_driven.coupling_scheme ==
                         CouplingScheme::monolithic ?
                     0. :
                     drained_compliance(prm))
    , biot(flow.dof_handler())
    // The skeleton starts at rest: u^0 = u^{-1}.
    , u_previous(solid.displacement())
  {
    // 'Flow/Pressure stabilisation = automatic' switches it on for the
    // monolithic step: in a tight rock its u-p system is near the
    // undrained limit, where Q1-Q1 needs it (doc/verification.md).
    if (prm.fluid_driven.acceleration == CouplingAcceleration::anderson)
      anderson =
        std::make_unique<AndersonAcceleration>(prm.fluid_driven.anderson_depth);
    if (prm.fluid_driven.coupling_scheme == CouplingScheme::monolithic)
      monolithic = std::make_unique<MonolithicCoupledStep<dim>>(
        flow,
        solid,
        prm,
        typename MonolithicCoupledStep<dim>::Options{true,
                                                     true,
                                                     "fluid driven"});
  }

  template <int dim>
  double
  FlowSolidCoupling<dim>::drained_compliance(const Parameters &prm)
  {
    return 1. / drained_bulk_modulus<dim>(prm.material);
  }

  template <int dim>
  void
  FlowSolidCoupling<dim>::solve_solid(const double       time,
                                      const unsigned int step,
                                      Report            &report,
                                      const double       reduction,
                                      const bool         breaking)
  {
    solid.set_pore_pressure(flow.pressure(), solid.rock_biot_coefficients());
    const auto r = breaking ?
                     solid.solve(step, time) :
                     solid.solve_without_breaking(step, time, reduction);
    report.solid.solves += r.solves;
    report.solid.iterations += r.iterations;
    report.solid.linear_iterations += r.linear_iterations;
    report.solid.multigrid_setups += r.multigrid_setups;
    report.solid.bonds_broken += r.bonds_broken;
    report.solid.frozen_nodes = r.frozen_nodes;
    report.solid.cascade_capped =
      report.solid.cascade_capped || r.cascade_capped;
    report.solid.residual = r.residual;
  }

  template <int dim>
  typename FlowSolidCoupling<dim>::Report
  FlowSolidCoupling<dim>::advance(
    const double                           time,
    const double                           dt,
    const DamagePermeabilityCoupling<dim> &coupling,
    const bool                             properties_changed,
    const unsigned int                     step)
  {
    if (monolithic)
      {
        const auto step_report =
          monolithic->advance(time, dt, coupling, properties_changed, step);
        Report report;
        report.flow                 = step_report.flow;
        report.solid.solves         = step_report.cascade_rounds + 1;
        report.solid.iterations     = step_report.iterations;
        report.solid.bonds_broken   = step_report.bonds_broken;
        report.solid.frozen_nodes   = solid.n_frozen();
        report.solid.cascade_capped = step_report.cascade_capped;
        report.solid.residual       = step_report.residual_u;
        report.coupling_iterations  = step_report.iterations;
        return report;
      }
    const MPI_Comm comm = solid.peridynamic_solid().communicator();
    if (!biot_assembled || properties_changed)
      {
        const auto scope = section(solid.timer(), "coupling: Biot matrix");
        biot.assemble(coupling);
        biot_assembled = true;
        du.reinit(biot.displacement_dofs(), comm);
        volume.reinit(flow.dof_handler().locally_owned_dofs(), comm);
        content_jump.reinit(volume);
      }
    // The skeleton's whole fluid content (BiotCouplingMatrix::
    // content_jump): the jump at the displacement the flow accounted last,
    // u^n, or u^n less the lagged change @p lag where the flow lags the
    // solid; zero unless the coefficients changed.
    const bool whole_content = coupling.counts_cut_cells();
    content_jump             = 0;
    const auto take_content_jump =
      [&](const TrilinosWrappers::MPI::Vector *lag) {
        if (!whole_content || (!properties_changed && biot.has_content()))
          return;
        TrilinosWrappers::MPI::Vector accounted_at(du);
        solid.whole_displacement(accounted_at);
        if (lag)
          accounted_at -= *lag;
        biot.content_jump(accounted_at, content_jump);
      };
    Report               report;
    const CouplingScheme scheme = prm.fluid_driven.coupling_scheme;
    if (scheme == CouplingScheme::staggered ||
        scheme == CouplingScheme::stabilised_staggered)
      {
        // Step 1 with the lagged volume change Q^T (u^n - u^{n-1}),
        // then step 2. Stabilised: beta M p^k with the extrapolated
        // p^k = 2 p^n - p^{n-1}, that is + beta (dp^{n+1} - dp^n) on the
        // left-hand side.
        solid.displacement_change(u_previous, du);
        biot.volume_change(du, volume);
        take_content_jump(&du);
        volume += content_jump;
        if (whole_content)
          biot.add_content(volume);
        if (scheme == CouplingScheme::staggered)
          report.flow =
            flow.advance(time, dt, coupling, properties_changed, &volume);
        else
          {
            if (p_previous.size() == 0)
              p_previous = flow.pressure();
            const TrilinosWrappers::MPI::Vector extrapolated =
              extrapolated_pressure(flow.pressure());
            p_previous  = flow.pressure();
            report.flow = fixed_stress.single_pass(
              time, dt, coupling, properties_changed, volume, extrapolated);
          }
        u_previous = solid.displacement();
        solve_solid(time + dt, step, report);
        report.coupling_iterations = 1;
        return report;
      }

    // Fixed stress: iterate with Q^T (u^k - u^n) and p^k. Aitken's
    // dynamic relaxation (Irons and Tuck 1969; Kuettler and Wall 2008)
    // p^{k+1} = p^k + omega_k (p~ - p^k), or Anderson's acceleration,
    // speeds up the contraction; it changes the iterates, not the
    // converged step.
    const std::vector<double> u_n = solid.displacement();
    take_content_jump(nullptr); // at u^n, before the extrapolated guess
    TrilinosWrappers::MPI::Vector p_n(flow.pressure()), p_k(p_n);
    const IndexSet &owned_p = flow.dof_handler().locally_owned_dofs();
    TrilinosWrappers::MPI::Vector r(owned_p, comm), r_old(owned_p, comm),
      relaxed(owned_p, comm), x(owned_p, comm), g(owned_p, comm);
    if (anderson)
      anderson->restart();
    if (prm.fluid_driven.initial_guess == InitialGuess::extrapolated &&
        p_previous.size() > 0 && !broke_last_step)
      {
        p_k = extrapolated_pressure(p_n);
        extrapolate_displacement(u_n);
      }
    const double reduction = prm.fluid_driven.inner_solid_reduction;
    double       omega     = 1;
    // Each round of bond breaking restarts the relaxation.
    unsigned int round_start = 0, rounds = 0;
    // The flow's matrix, constraints and right-hand side but for the
    // iterate's terms once per step; its CG iterations summed.
    fixed_stress.begin(time, dt, coupling, properties_changed);
    unsigned int flow_iterations = 0;
    for (unsigned int k = 0;; ++k)
      {
        {
          const auto scope =
            section(solid.timer(), "coupling: skeleton volume");
          solid.displacement_change(u_n, du);
          biot.volume_change(du, volume);
          volume += content_jump;
        }
        flow_iterations += fixed_stress.solve_iterate(p_k, volume);
        // The pressure change of this iteration against that of the step.
        double      change = 0, step_change = 0, p_max = 0;
        const auto &p_new = flow.pressure();
        for (const auto i : flow.dof_handler().locally_owned_dofs())
          {
            change      = std::max(change, std::abs(p_new[i] - p_k[i]));
            step_change = std::max(step_change, std::abs(p_new[i] - p_n[i]));
            p_max       = std::max(p_max, std::abs(p_new[i]));
          }
        change      = Utilities::MPI::max(change, comm);
        step_change = Utilities::MPI::max(step_change, comm);
        p_max       = Utilities::MPI::max(p_max, comm);
        // Near a steady state the step's change tends to zero, and a
        // criterion relative to it alone asks for more than the solid
        // can give: it is solved to 'Solid/Residual tolerance' of its
        // load, of which alpha p is part, so the iterates' pressure is
        // not defined better than that fraction of |p| (in Ex. 6 at
        // Q = 2e-3 near t = 2 s, changes of 0.03 Pa between iterates
        // against a relative limit of 0.027 Pa, at p = 0.26 MPa).
        const double limit = std::max(prm.fluid_driven.tolerance * step_change,
                                      prm.solid.residual_tolerance * p_max);
        for (const auto i : owned_p)
          r[i] = p_new[i] - p_k[i];
        r.compress(VectorOperation::insert);
        if (anderson)
          {
            for (const auto i : owned_p)
              {
                x[i] = p_k[i];
                g[i] = p_new[i];
              }
            x.compress(VectorOperation::insert);
            g.compress(VectorOperation::insert);
            relaxed = anderson->next(x, g);
          }
        else
          {
            if (k > round_start)
              {
                r_old.sadd(-1., 1., r); // r - r_old
                const double d2 = r_old.norm_sqr();
                if (d2 > 0)
                  omega =
                    std::clamp(-omega * ((r_old * r) - d2) / d2, 0.05, 20.);
              }
            r_old = r;
            for (const auto i : owned_p)
              relaxed[i] = p_k[i] + omega * r[i];
            relaxed.compress(VectorOperation::insert);
          }
        p_k = relaxed;
        fixed_stress.relax_to(p_k);
        report.coupling_iterations = k + 1;
        report.pressure_change     = step_change > 0 ? change / step_change : 0;
        const bool converged       = change <= limit;
        solve_solid(time + dt, step, report, reduction, false);
        // Bonds break on a converged coupled state only: breaking on
        // the iterates made the result depend on the path of the
        // iteration (3 % in p_inj on tests/scenes/fluid_driven_small.prm
        // between two initial guesses at tolerance 1e-6).
        if (converged && report.solid.residual <= prm.solid.residual_tolerance)
          {
            const auto changes = solid.break_bonds();
            if (!changes.changed())
              break;
            report.solid.bonds_broken += changes.bonds_broken;
            report.solid.frozen_nodes = solid.n_frozen();
            if (++rounds >= prm.solid.max_cascade_rounds)
              {
                report.solid.cascade_capped = true;
                break;
              }
            // Re-solve the solid under the same pressure before the
            // next flow solve, so that the flow sees the broken state
            // and the next convergence test means something.
            solve_solid(time + dt, step, report, reduction, false);
            round_start = k + 1;
            omega       = 1;
            if (anderson)
              anderson->restart();
          }
        if (k + 1 - round_start >= prm.fluid_driven.max_iterations)
          {
            std::ostringstream s;
            s << "the fixed-stress iteration did not converge at t = "
              << time + dt << " s: after " << k + 1 - round_start
              << " iterations max |p^{k+1} - p^k| = " << change
              << " Pa at x = (" << largest_entry_at(flow.dof_handler(), r, comm)
              << "), " << report.pressure_change
              << " of the step's change (tolerance "
              << prm.fluid_driven.tolerance << "; limit " << limit
              << " Pa), solid |r|/|load| = " << report.solid.residual
              << " (tolerance " << prm.solid.residual_tolerance
              << "). Where the iteration stalls (a tight or soft rock, very "
                 "short steps) 'Fluid driven/Coupling scheme = monolithic' "
                 "converges (with 'Solid/Broken bond pressure = more "
                 "damaged end'); otherwise raise 'Fluid driven/Maximum "
                 "coupling iterations' or shorten 'Time/Time step'";
            throw NumericalError(s.str());
          }
      }
    u_previous      = u_n;
    p_previous      = p_n;
    broke_last_step = report.solid.bonds_broken > 0;
    // The checks and the balance of the final state, p^{n+1} and the
    // skeleton's change of the whole step Q^T (u^{n+1} - u^n), once.
    solid.displacement_change(u_n, du);
    biot.volume_change(du, volume);
    volume += content_jump;
    report.flow = fixed_stress.complete(time, dt, coupling, volume);
    report.flow.linear_iterations = flow_iterations;
    if (whole_content)
      biot.add_content(volume);
    return report;
  }

  // 2 p^n - p^{n-1}, on the owned entries, with the ghosts imported.
  template <int dim>
  TrilinosWrappers::MPI::Vector
  FlowSolidCoupling<dim>::extrapolated_pressure(
    const TrilinosWrappers::MPI::Vector &p_n) const
  {
    const IndexSet &owned = flow.dof_handler().locally_owned_dofs();
    TrilinosWrappers::MPI::Vector owned_part(owned, p_n.get_mpi_communicator());
    for (const auto i : owned)
      owned_part[i] = 2 * p_n[i] - p_previous[i];
    owned_part.compress(VectorOperation::insert);
    TrilinosWrappers::MPI::Vector result(p_n);
    result = owned_part;
    return result;
  }

  // 2 u^n - u^{n-1} on the DoFs that are not frozen (a frozen node is held
  // at its u^n by the solid; the prescribed values are reset by its loads
  // anyway).
  template <int dim>
  void
  FlowSolidCoupling<dim>::extrapolate_displacement(
    const std::vector<double> &u_n)
  {
    std::vector<double> u = u_n;
    const std::size_t   n = dim * solid.peridynamic_solid().n_owned_nodes();
    for (std::size_t k = 0; k < n; ++k)
      u[k] = 2 * u_n[k] - u_previous[k];
    solid.set_free_displacement(u);
  }

  template <int dim>
  void
  FlowSolidCoupling<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    solid.peridynamic_solid().serialize_owned(checkpoint,
                                              "coupling/previous displacement",
                                              dim,
                                              u_previous);
    bool has_pressure = p_previous.size() > 0;
    checkpoint.value("coupling/has previous pressure", has_pressure);
    if (has_pressure)
      {
        if (!checkpoint.saving())
          p_previous = flow.pressure();
        checkpoint.node_field("coupling/previous pressure", p_previous);
      }
    checkpoint.value("coupling/broke last step", broke_last_step);
    // The whole fluid content the flow accounted ('cut cells'), so that a
    // resumed step takes up the same content jump. It is a nodal integral,
    // not a field: on a mesh refined since (more pressure DoFs) it is not
    // interpolated but dropped, and that step has no jump.
    auto &content =
      (monolithic ? monolithic->biot_matrix() : biot).accounted_content();
    bool                    has_content = content.size() > 0;
    types::global_dof_index n_dofs      = flow.dof_handler().n_dofs();
    checkpoint.value("coupling/has skeleton content", has_content);
    checkpoint.value("coupling/skeleton content DoFs", n_dofs);
    if (has_content && n_dofs == flow.dof_handler().n_dofs())
      {
        if (!checkpoint.saving())
          content.reinit(flow.dof_handler().locally_owned_dofs(),
                         flow.dof_handler().get_communicator());
        checkpoint.node_field("coupling/skeleton content", content);
      }
    if (!checkpoint.saving())
      solid.set_owned(u_previous);
  }

  template class FlowSolidCoupling<2>;
  template class FlowSolidCoupling<3>;
} // namespace hfpd
