#include <hfpd/coupled/monolithic_coupled_step.h>
#include <hfpd/errors.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/linear_algebra/trilinos_row.h>
#include <hfpd/peridynamics/hanging_vertices.h>
#include <hfpd/peridynamics/peridynamic_volume_coupling.h>
#include <hfpd/timer_section.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace hfpd
{
  template <int dim>
  MonolithicCoupledStep<dim>::MonolithicCoupledStep(
    DarcyFlow<dim>         &flow,
    QuasiStaticSolver<dim> &solid,
    const Parameters       &prm,
    const Options          &options)
    : flow(flow)
    , options(options)
    , flow_step(flow, options.stabilise_automatically)
    , solid(solid)
    , prm(prm)
    , biot(flow.dof_handler())
    , conjugate_pore_force(prm.solid.pore_pressure_force !=
                           PorePressureForce::peridynamic)
    , pore_force_coefficients(
        conjugate_pore_force ?
          QuasiStaticSolver<dim>::BiotCoefficients::none() :
          solid.rock_biot_coefficients())
    , direct(solid.peridynamic_solid().communicator(),
             is_symmetric() ?
               SparseDirectMumps::Symmetry::symmetric_indefinite :
               SparseDirectMumps::Symmetry::general)
  {
    owned = interleaved_owned(flow.dof_handler().locally_owned_dofs(), dim + 1);
    // A typical diagonal entry of the tangent, as in NewtonAmgSolver.
    const double dx = solid.peridynamic_solid().scene_of().dx;
    solid_row_scale = solid.force_state().b * std::pow(dx, dim) / (dx * dx);
  }

  // The Jacobian in its symmetric form (with the finite element pore
  // force): the solid rows divided by solid_row_scale s, the fluid rows
  // multiplied by -step_scale/s, so that the u-p block is -Q/s in both:
  //   [ K/s     -Q/s           ]
  //   [ -Q^T/s  -(S + theta dt H)/s ].
  // A frozen displacement or a prescribed pressure has an identity row and
  // no column: its increment is zero (the trial state holds its value),
  // so dropping its column changes nothing but the symmetry.
  //
  // On a graded mesh the unknowns are those of the conforming space: a
  // hanging vertex's follow its parents', x_h = sum_a w_ha x_a, so its
  // columns go to its parents' with the weights, its rows are added to
  // theirs (P^T J P, as the residuals are condensed), and its own rows are
  // identities (increment zero; the solution is interpolated afterwards).
  // The flow's matrix is condensed already (its constraints hold the
  // hanging vertices); the tangent, the pore force and Q^T are not.
  template <int dim>
  void
  MonolithicCoupledStep<dim>::assemble_jacobian()
  {
    const auto  &pd            = solid.peridynamic_solid();
    const auto  &forces        = solid.force_state();
    const auto  &frozen        = solid.frozen();
    const auto  &frozen_column = solid.frozen_columns();
    const auto  *hanging_nodes = solid.hanging_vertices();
    const auto  &A             = flow_step.matrix();
    const auto  &Qt            = biot.transpose();
    const auto  &Q             = biot.matrix();
    const auto  &constraints   = flow_step.constraints();
    const auto  &hanging       = flow_step.hanging_constraints();
    const double fluid_scale   = -flow_step.scale() / solid_row_scale;
    const bool   symmetric     = is_symmetric();
    jacobian.clear();
    std::vector<std::int32_t> columns, pore_columns,
      slot(pd.n_local_nodes(), -1);
    std::vector<double> blocks, pore;
    // Frozen displacements by global u DoF, for the Q^T columns (nodes
    // that share a cell with an owned node: all are local PD nodes).
    IndexSet frozen_dofs(dim * flow.dof_handler().n_dofs());
    for (std::size_t k = 0; k < pd.n_local_nodes(); ++k)
      for (unsigned int e = 0; e < dim; ++e)
        if (frozen_column[dim * k + e])
          frozen_dofs.add_index(dim * pd.global_index[k] + e);
    frozen_dofs.compress();
    const ParentUnknowns parents = prescribed_parents();

    // The unknowns an entry's row or column stands for, with weights.
    using Targets = std::vector<std::pair<types::global_dof_index, double>>;
    Targets    rows, targets;
    const auto itself = [](Targets &t, const types::global_dof_index index) {
      t.assign(1, {index, 1.});
    };
    // The free unknowns of component c at the parents of hanging vertex g.
    const auto to_parents =
      [&](Targets &t, const types::global_dof_index g, const unsigned int c) {
        const auto *entries = hanging.get_constraint_entries(g);
        AssertThrow(entries != nullptr,
                    ExcMessage("the hanging vertex " + std::to_string(g) +
                               " has no constraint on this rank"));
        t.clear();
        for (const auto &[a, w] : *entries)
          if (!parents.prescribed(block_index(a, c)))
            t.emplace_back(block_index(a, c), w);
      };
    const auto add = [&](const Targets &to_rows,
                         const Targets &to_columns,
                         const double   value) {
      for (const auto &[row, w_row] : to_rows)
        for (const auto &[column, w_column] : to_columns)
          if (!symmetric || column <= row)
            jacobian.add(row, column, w_row * w_column * value);
    };
    const auto hangs = [&](const std::size_t k) {
      return hanging_nodes != nullptr && hanging_nodes->hanging()[k];
    };
    for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
      {
        const auto g = pd.global_index[i];
        forces.tangent_row(i, columns, blocks, slot);
        pore_columns.clear();
        if (!conjugate_pore_force)
          forces.pore_pressure_row(i,
                                   solid.pore_pressure_field(),
                                   pore_columns,
                                   pore,
                                   solid.biot_coefficients());
        for (unsigned int r = 0; r < dim; ++r)
          {
            const auto row = block_index(g, r);
            if (hangs(i) || frozen[dim * i + r])
              jacobian.add(row, row, 1.);
            if (hangs(i))
              to_parents(rows, g, r);
            else if (frozen[dim * i + r])
              continue;
            else
              itself(rows, row);
            // K = -dF/du, and -G = -dF/dp.
            for (std::size_t c = 0; c < columns.size(); ++c)
              for (unsigned int e = 0; e < dim; ++e)
                {
                  const auto k = columns[c];
                  if (hangs(k))
                    to_parents(targets, pd.global_index[k], e);
                  else if (frozen[dim * k + e])
                    continue;
                  else
                    itself(targets, block_index(pd.global_index[k], e));
                  add(rows,
                      targets,
                      blocks[dim * dim * c + r * dim + e] / solid_row_scale);
                }
            for (std::size_t c = 0; c < pore_columns.size(); ++c)
              {
                const auto k = pore_columns[c];
                if (hangs(k))
                  to_parents(targets, pd.global_index[k], dim);
                else
                  itself(targets, block_index(pd.global_index[k], dim));
                add(rows, targets, -pore[dim * c + r] / solid_row_scale);
              }
            if (conjugate_pore_force)
              for_each_in_row(Q,
                              dim * g + r,
                              [&](const auto j, const double q) {
                                if (hanging.is_constrained(j))
                                  to_parents(targets, j, dim);
                                else if (constraints.is_constrained(j))
                                  return;
                                else
                                  itself(targets, block_index(j, dim));
                                add(rows, targets, -q / solid_row_scale);
                              });
          }
        // The fluid row as DarcyFlow assembled it (a prescribed pressure's
        // row is its diagonal alone), plus Q^T on the free rows.
        const auto row = block_index(g, dim);
        if (hanging.is_constrained(g))
          {
            jacobian.add(row, row, 1.);
            to_parents(rows, g, dim);
          }
        else if (constraints.is_constrained(g))
          {
            jacobian.add(row, row, 1.);
            continue;
          }
        else
          {
            itself(rows, row);
            for_each_in_row(A, g, [&](const auto j, const double a) {
              if (!constraints.is_constrained(j) &&
                  (!symmetric || j <= g)) // the condensed rows of DarcyFlow
                jacobian.add(row, block_index(j, dim), fluid_scale * a);
            });
          }
        for_each_in_row(Qt, g, [&](const auto j, const double q) {
          const auto v = j / dim;
          if (hanging.is_constrained(v))
            to_parents(targets, v, j % dim);
          else if (frozen_dofs.is_element(j))
            return;
          else
            itself(targets, block_index(v, j % dim));
          add(rows, targets, fluid_scale * q / flow_step.scale());
        });
      }
  }

  template <int dim>
  typename MonolithicCoupledStep<dim>::ParentUnknowns
  MonolithicCoupledStep<dim>::prescribed_parents() const
  {
    ParentUnknowns result;
    const auto    &hanging = flow_step.hanging_constraints();
    if (solid.hanging_vertices() == nullptr)
      return result;
    const auto &pd          = solid.peridynamic_solid();
    const auto &constraints = flow_step.constraints();
    result.needed.set_size(owned.size());
    for (const auto &line : hanging.get_lines())
      for (const auto &entry : line.entries)
        result.needed.add_range(block_index(entry.first, 0),
                                block_index(entry.first, dim) + 1);
    result.needed.compress();
    TrilinosWrappers::MPI::Vector flags(owned, pd.communicator());
    for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
      {
        const auto g = pd.global_index[i];
        for (unsigned int e = 0; e < dim; ++e)
          flags[block_index(g, e)] = solid.frozen_columns()[dim * i + e];
        flags[block_index(g, dim)] =
          constraints.is_constrained(g) && !hanging.is_constrained(g);
      }
    flags.compress(VectorOperation::insert);
    result.flags.reinit(owned, result.needed, pd.communicator());
    result.flags = flags;
    return result;
  }

  template <int dim>
  void
  MonolithicCoupledStep<dim>::factorise(const double dt, Report &report)
  {
    {
      const auto scope =
        section(solid.timer(), options.name + ": assemble Jacobian");
      assemble_jacobian();
    }
    const auto scope = section(solid.timer(), options.name + ": factorise");
    direct.factorize(owned.size(), jacobian);
    jacobian_current  = true;
    jacobian_stale    = false;
    jacobian_revision = solid.tangent_revision();
    jacobian_dt       = dt;
    ++report.factorisations;
  }

  template <int dim>
  typename MonolithicCoupledStep<dim>::Report
  MonolithicCoupledStep<dim>::advance(
    const double                           time,
    const double                           dt,
    const DamagePermeabilityCoupling<dim> &coupling,
    const bool                             properties_changed,
    const unsigned int                     step)
  {
    const bool rebuilt =
      flow_step.assemble(time, dt, coupling, properties_changed);
    // The PD families' Q does not depend on the element properties.
    if (prm.solid.pore_pressure_force ==
        PorePressureForce::peridynamic_dilatation)
      {
        if (!biot_assembled)
          assemble_dilatation_coupling();
      }
    else if (!biot_assembled || properties_changed)
      biot.assemble(coupling);
    biot_assembled = true;
    // The skeleton's whole fluid content (BiotCouplingMatrix::
    // content_jump): the jump at u^n, zero unless the coefficients changed.
    const bool whole_content = coupling.counts_cut_cells();
    if (whole_content)
      {
        const auto comm = solid.peridynamic_solid().communicator();
        content_jump.reinit(flow.dof_handler().locally_owned_dofs(), comm);
        if (properties_changed || !biot.has_content())
          {
            TrilinosWrappers::MPI::Vector u_n(biot.displacement_dofs(), comm);
            solid.whole_displacement(u_n);
            biot.content_jump(u_n, content_jump);
          }
      }
    // A new step length changes the fluid block S + theta dt H only: the
    // old factors are tried as a chord iteration too, and undone where
    // they do not contract (a step twice as long, typically). A step
    // shortened to land on a sample time and the one after it, back at
    // the old length, then need no factorisation (adaptive steps change
    // dt often). Not from the undrained step's factors (dt = 0), nor with
    // a force plate, whose unit response needs exact factors.
    if (dt != jacobian_dt && (jacobian_dt <= 0 || solid.has_force_plate()))
      jacobian_current = false;
    else if (dt != jacobian_dt || rebuilt || properties_changed ||
             solid.tangent_revision() != jacobian_revision)
      jacobian_stale = true;

    // The trial state: p^n with the prescribed pressures of t + dt, u^n
    // with the prescribed displacements (set by update_loads()).
    const auto &nodes = flow.dof_handler().locally_owned_dofs();
    const auto  comm  = solid.peridynamic_solid().communicator();
    TrilinosWrappers::MPI::Vector p(nodes, comm), volume(nodes, comm);
    p = flow_step.old_pressure();
    flow_step.constraints().distribute(p);
    const Step this_step{time, dt, step, solid.displacement()};
    Report     report;
    iterate(this_step, p, volume, report);
    if (solid.has_force_plate())
      balance_force_plate(this_step, p, volume, report);
    else if (solid.has_rigid_plate())
      solid.measure_plate_reaction(pore_force_at_nodes(p));
    report.flow = flow_step.complete(p, time, dt, coupling, volume);
    report.flow.linear_iterations = report.iterations;
    if (whole_content)
      biot.add_content(volume);
    return report;
  }

  // Q^T's rows are PeridynamicVolumeCoupling's volume rows, Q's its force
  // rows, each the other's transpose, so the 'finite element' path of this
  // class (Q p in the solid rows, Q^T in the fluid row, LDL^T) solves the
  // consistent PD system. A broken bond carries the crack's pressure
  // instead, which that volume does not see: SceneKind::check() refuses
  // scenes with cracks.
  template <int dim>
  void
  MonolithicCoupledStep<dim>::assemble_dilatation_coupling()
  {
    const auto                          &pd    = solid.peridynamic_solid();
    const double                         alpha = prm.material.biot_coefficient;
    const PeridynamicVolumeCoupling<dim> coupling(pd);
    std::unordered_map<types::global_dof_index, std::size_t> local;
    for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
      local[pd.global_index[i]] = i;
    std::vector<std::int32_t> columns;
    biot.assemble_from_rows([&](const types::global_dof_index g, auto &rows) {
      const std::size_t i = local.at(g);
      coupling.volume_row(i, alpha, columns, rows.qt_values);
      rows.u_columns.clear();
      for (const auto c : columns)
        for (unsigned int e = 0; e < dim; ++e)
          rows.u_columns.push_back(dim * pd.global_index[c] + e);
      coupling.force_row(i, alpha, columns, rows.q_values);
      rows.p_columns.clear();
      for (const auto c : columns)
        rows.p_columns.push_back(pd.global_index[c]);
    });
  }

  template <int dim>
  std::vector<double>
  MonolithicCoupledStep<dim>::pore_force_at_nodes(
    const TrilinosWrappers::MPI::Vector &p)
  {
    if (!conjugate_pore_force)
      return {}; // part of the solid's loads
    const auto                   &pd = solid.peridynamic_solid();
    TrilinosWrappers::MPI::Vector pore_force(biot.displacement_dofs(),
                                             pd.communicator());
    biot.matrix().vmult(pore_force, p);
    std::vector<double> force(dim * pd.n_owned_nodes());
    for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        force[dim * i + d] = pore_force[dim * pd.global_index[i] + d];
    return force;
  }

  // The step is linear in the plate's displacement U (no bonds break), so
  // the reaction R(U) is affine: two solves at U_a (the last U) and U_b
  // give the U with R = P and, by the same combination, the state; a last
  // pass checks both residuals (it needs no solve when they hold). The
  // second solve reuses the factorisation, so the plate costs one forward
  // and backward substitution per step.
  template <int dim>
  void
  MonolithicCoupledStep<dim>::balance_force_plate(
    const Step                    &step,
    TrilinosWrappers::MPI::Vector &p,
    TrilinosWrappers::MPI::Vector &volume,
    Report                        &report)
  {
    const double load   = solid.plate_load(step.time + step.dt);
    const double U_a    = solid.plate_displacement();
    const double R_a    = solid.measure_plate_reaction(pore_force_at_nodes(p));
    const double misfit = load - R_a;
    if (std::abs(misfit) <= 1e-14 * std::max(std::abs(load), std::abs(R_a)) ||
        (load == 0 && R_a == 0))
      return;
    if (!(plate_stiffness > 0))
      {
        // A first trial from the oedometric stiffness of the column under
        // the plate; any U_b != U_a gives the same result.
        const auto  &scene = solid.peridynamic_solid().scene_of();
        const int    side  = scene.rigid_plate_side;
        const double E     = prm.material.youngs_modulus;
        const double nu    = prm.material.poissons_ratio;
        double       area  = 1;
        for (unsigned int a = 0; a < dim; ++a)
          if (a != unsigned(side) / 2)
            area *= scene.upper_right[a] - scene.lower_left[a];
        const double length =
          scene.upper_right[side / 2] - scene.lower_left[side / 2];
        plate_stiffness =
          E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) * area / length;
      }
    const std::vector<double>           u_a = solid.displacement();
    const TrilinosWrappers::MPI::Vector p_a(p);
    const double                        U_b = U_a + misfit / plate_stiffness;
    solid.set_plate_displacement(U_b);
    iterate(step, p, volume, report);
    const double R_b = solid.measure_plate_reaction(pore_force_at_nodes(p));
    if (!(std::abs(R_b - R_a) > 0) || !std::isfinite(R_b))
      throw NumericalError(
        "consolidation, step " + std::to_string(step.number) +
        ": the rigid plate's reaction does not change with its "
        "displacement (nothing holds the body against the plate).");
    plate_stiffness            = (R_b - R_a) / (U_b - U_a);
    const double        lambda = misfit / (R_b - R_a);
    std::vector<double> u      = solid.displacement();
    for (std::size_t k = 0; k < u.size(); ++k)
      u[k] = u_a[k] + lambda * (u[k] - u_a[k]);
    p.sadd(lambda, 1 - lambda, p_a);
    solid.set_plate_displacement(U_a + lambda * (U_b - U_a));
    solid.set_free_displacement(u);
    iterate(step, p, volume, report);
    solid.measure_plate_reaction(pore_force_at_nodes(p));
  }

  template <int dim>
  void
  MonolithicCoupledStep<dim>::iterate(const Step                    &step,
                                      TrilinosWrappers::MPI::Vector &p,
                                      TrilinosWrappers::MPI::Vector &volume,
                                      Report                        &report)
  {
    const double time = step.time, dt = step.dt;
    const auto  &u_old       = step.u_old;
    const auto  &pd          = solid.peridynamic_solid();
    const auto   comm        = pd.communicator();
    const auto  &nodes       = flow.dof_handler().locally_owned_dofs();
    const auto  &constraints = flow_step.constraints();
    const auto   where       = [&]() {
      std::ostringstream s;
      s << options.name << ", step " << step.number << ", t = " << time + dt
        << " s: ";
      return s.str();
    };
    TrilinosWrappers::MPI::Vector p_ghosted(flow_step.old_pressure());
    p_ghosted = p;
    TrilinosWrappers::MPI::Vector du(biot.displacement_dofs(), comm),
      r_p(nodes, comm), b(owned, comm), x(owned, comm),
      pore_force(biot.displacement_dofs(), comm);
    std::vector<double> r_u;
    const double        tolerance   = prm.solid.residual_tolerance;
    double              reference_u = 0, reference_p = 0;
    // A solve with stale factors is undone when it did not cut the
    // residual by reuse_reduction: the state before it, and its residual.
    std::vector<double>           u_before;
    TrilinosWrappers::MPI::Vector p_before;
    bool                          solved_stale = false;
    double                        before       = 0;
    // The solve count at the last converged state (bonds broke there).
    unsigned int round_start = 0;
    for (unsigned int iteration = 0;; ++iteration)
      {
        // The 'finite element' pore force is added here, Q p; the
        // 'peridynamic' one is part of the solid's loads.
        solid.set_pore_pressure(p_ghosted, pore_force_coefficients);
        const double load_u = solid.update_loads(time + dt);
        double       norm_u = solid.residual(solid.displacement(), r_u);
        if (conjugate_pore_force)
          {
            biot.matrix().vmult(pore_force, p);
            // Condensed as the residual is (a graded mesh).
            std::vector<double> force(r_u.size(), 0.);
            for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
              for (unsigned int d = 0; d < dim; ++d)
                force[dim * i + d] = pore_force[dim * pd.global_index[i] + d];
            solid.condense(force);
            double norm2 = 0;
            for (std::size_t k = 0; k < r_u.size(); ++k)
              {
                double &r = r_u[k];
                if (!solid.frozen()[k])
                  r += force[k];
                norm2 += r * r;
              }
            norm_u = std::sqrt(Utilities::MPI::sum(norm2, comm));
          }
        solid.displacement_change(u_old, du);
        biot.volume_change(du, volume);
        if (content_jump.size() > 0)
          volume += content_jump;
        flow_step.matrix().vmult(r_p, p);
        for (const auto g : nodes)
          if (constraints.is_constrained(g))
            r_p[g] = 0;
        r_p.compress(VectorOperation::insert);
        // The sizes of the fluid row's terms at this iterate, A p and
        // Q^T (u - u^n) (free rows), for its reference below.
        const double norm_storage = r_p.l2_norm();
        const double norm_volume  = volume.l2_norm() / flow_step.scale();
        r_p.sadd(-1., 1., flow_step.rhs());
        r_p.add(-1. / flow_step.scale(), volume);
        for (const auto g : nodes)
          if (constraints.is_constrained(g))
            r_p[g] = 0;
        r_p.compress(VectorOperation::insert);
        const double norm_p = r_p.l2_norm();
        const bool   finite = std::isfinite(norm_u) && std::isfinite(norm_p);
        if (!finite && !solved_stale)
          throw NumericalError(where() +
                               "the residual of the u-p system is not finite.");
        if (iteration == 0)
          {
            // Near a steady state the step's own terms all tend to zero;
            // the fluid volume the skeleton holds in total, Q^T u, keeps
            // the fluid row's reference finite.
            TrilinosWrappers::MPI::Vector held(volume);
            solid.whole_displacement(du);
            biot.volume_change(du, held);
            solid.displacement_change(u_old, du);
            reference_u = std::max(norm_u, load_u);
            reference_p = std::max({norm_p,
                                    flow_step.rhs().l2_norm(),
                                    held.l2_norm() / flow_step.scale()});
          }
        // The undrained step of a load that acts from t = 0+ starts from
        // rest: p^n = 0 inside and u^n = 0 make the right-hand side, the
        // held volume and the trial residual of the fluid row all zero (or
        // round-off, where prescribed pressures enter it), so a reference
        // taken there alone measured the solution's round-off against
        // round-off (|r_p|/|rhs| = 918 at step 0 for a sudden side
        // pressure). The row's own terms at the iterate, S p and
        // Q^T (u - u^n) there, are the scale of what it balances.
        reference_p = std::max({reference_p, norm_storage, norm_volume});
        // Likewise the solid's load grows with the pore force of the
        // iterate: with fixed sides and no traction it is zero at such a
        // trial state, and a reference taken there alone accepted the first
        // solve unchecked.
        reference_u           = std::max(reference_u, load_u);
        report.residual_u     = reference_u > 0 ? norm_u / reference_u : 0.;
        report.residual_p     = reference_p > 0 ? norm_p / reference_p : 0.;
        const double residual = std::max(report.residual_u, report.residual_p);
        if (solved_stale && !(finite && residual <= reuse_reduction * before))
          {
            // The old factors no longer contract: undo their solve, and
            // factorise this system.
            solid.set_free_displacement(u_before);
            p                = p_before;
            p_ghosted        = p;
            solved_stale     = false;
            jacobian_current = false;
            --iteration;
            continue;
          }
        if (solved_stale && residual > tolerance)
          {
            // They contract, but would they reach the tolerance within the
            // solves left? Otherwise factorise before the next one.
            const double needed =
              std::log(tolerance / residual) / std::log(residual / before);
            const double left = double(prm.solid.max_newton_iterations) -
                                (iteration - round_start);
            if (needed > left - 1)
              jacobian_current = false;
          }
        solved_stale = false;
        before       = residual;
        if (report.residual_u <= tolerance && report.residual_p <= tolerance)
          {
            if (!options.breaks_bonds)
              break;
            const auto changes = solid.break_bonds();
            if (!changes.changed())
              break;
            report.bonds_broken += changes.bonds_broken;
            if (++report.cascade_rounds >= prm.solid.max_cascade_rounds)
              {
                report.cascade_capped = true;
                break;
              }
            // The broken bonds change the tangent: the factors are stale.
            jacobian_stale = true;
            round_start    = iteration;
            --iteration;
            continue;
          }
        if (iteration - round_start >= prm.solid.max_newton_iterations)
          {
            std::ostringstream s;
            s << where() << "|r_u|/|load| = " << report.residual_u
              << ", |r_p|/|rhs| = " << report.residual_p << " after "
              << iteration - round_start
              << " solves ('Solid/Maximum Newton iterations'); tolerance "
              << tolerance << ".";
            throw NumericalError(s.str());
          }
        if (!jacobian_current)
          factorise(dt, report);
        if (jacobian_stale)
          {
            u_before     = solid.displacement();
            p_before     = p;
            solved_stale = true;
          }
        for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
          {
            const auto g = pd.global_index[i];
            for (unsigned int d = 0; d < dim; ++d)
              // residual() is 0 at frozen components, as their identity
              // rows need.
              b[block_index(g, d)] = r_u[dim * i + d] / solid_row_scale;
            b[block_index(g, dim)] =
              -flow_step.scale() / solid_row_scale * r_p[g];
          }
        b.compress(VectorOperation::insert);
        {
          const auto scope = section(solid.timer(), options.name + ": solve");
          direct.solve(x, b);
        }
        // The frozen components' increments are zero (identity rows).
        std::vector<double> u = solid.displacement();
        for (std::size_t i = 0; i < pd.n_owned_nodes(); ++i)
          {
            const auto g = pd.global_index[i];
            for (unsigned int d = 0; d < dim; ++d)
              u[dim * i + d] += x[block_index(g, d)];
            p[g] += x[block_index(g, dim)];
          }
        p.compress(VectorOperation::insert);
        // A hanging vertex's pressure from its parents' (a graded mesh).
        flow_step.hanging_constraints().distribute(p);
        solid.set_free_displacement(u);
        p_ghosted = p;
        ++report.iterations;
      }
  }

  template class MonolithicCoupledStep<2>;
  template class MonolithicCoupledStep<3>;
} // namespace hfpd
