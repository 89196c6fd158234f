#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <hfpd/elastic_moduli.h>
#include <hfpd/flow/biot_coupling_matrix.h>
#include <hfpd/flow/darcy_flow.h>
#include <hfpd/flow/q1_element_matrices.h>
#include <hfpd/timer_section.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <cmath>
#include <optional>
#include <sstream>

namespace hfpd
{
  template <int dim>
  DarcyFlow<dim>::DarcyFlow(
    const Scene<dim>                                &scene,
    const Parameters                                &prm,
    const parallel::distributed::Triangulation<dim> &tria)
    : scene(scene)
    , prm(prm)
    , comm(tria.get_communicator())
    , fe(1)
    , dofs(tria)
  {}

  template <int dim>
  void
  DarcyFlow<dim>::setup()
  {
    dofs.distribute_dofs(fe);
    owned = dofs.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    hanging.clear();
    hanging.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dofs, hanging);
    hanging.close();
    if (dofs.get_triangulation().has_hanging_nodes())
      hanging_rows = std::make_unique<HangingNodeCondensation>(dofs, 1);

    make_constraints(0.);
    // The pattern must allow every constrained DoF's row: build it with
    // keep_constrained_dofs = false and the current constraint set (the set
    // of constrained DoFs never changes, only their values).
    TrilinosWrappers::SparsityPattern pattern(owned, owned, relevant, comm);
    DoFTools::make_sparsity_pattern(dofs, pattern, constraints, false);
    pattern.compress();
    system_matrix.reinit(pattern);
    system_rhs.reinit(owned, comm);
    solution.reinit(owned, relevant, comm);
    old_solution.reinit(owned, relevant, comm);
    // Initial state: p = 0 inside, the prescribed pressures on their sides
    // already at t = 0, so that a load applied "suddenly" acts from t = 0+
    // and the first step does not see the boundary values jump.
    {
      TrilinosWrappers::MPI::Vector initial(owned, comm);
      constraints.distribute(initial);
      solution = initial;
    }

    // Where each owned cell's DoFs sit in the ghosted vectors' local
    // storage: the time loop reads p^n and p^{n+1} through these indices
    // instead of a global-to-local lookup per access.
    cell_local_indices.clear();
    {
      const auto &map = solution.trilinos_vector().Map();
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(cell_dofs);
            for (const auto dof : cell_dofs)
              cell_local_indices.push_back(
                map.LID(static_cast<TrilinosWrappers::types::int_type>(dof)));
          }
    }

    matrices_of_level.clear();
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial() &&
          matrices_of_level.find(cell->level()) == matrices_of_level.end())
        {
          CellMatrices m;
          q1_element_matrices<dim>(cell, m.mass, m.stiffness);
          m.lumped_mass.assign(m.mass.m(), 0.);
          for (unsigned int i = 0; i < m.mass.m(); ++i)
            for (unsigned int j = 0; j < m.mass.n(); ++j)
              m.lumped_mass[j] += m.mass(i, j);
          if (prm.time.storage_matrix == StorageMatrix::lumped)
            {
              m.mass = 0;
              for (unsigned int i = 0; i < m.mass.m(); ++i)
                m.mass(i, i) = m.lumped_mass[i];
            }
          matrices_of_level.emplace(cell->level(), std::move(m));
        }

    std::vector<Point<dim>> locations;
    for (const auto &source : scene.sources)
      locations.push_back(source.location);
    source_points = std::make_unique<PointEvaluator<dim>>(dofs, locations);
    matrix_dt     = -1;
    fixed_stress_mass.clear(); // begin_coupled_step() builds it anew
  }

  template <int dim>
  void
  DarcyFlow<dim>::make_constraints(const double time)
  {
    constraints.clear();
    constraints.reinit(relevant);
    // Hanging vertices first: the boundary values then skip a hanging
    // vertex on a pressure side, which follows its parents there.
    DoFTools::make_hanging_node_constraints(dofs, constraints);
    const MappingQ<dim> mapping(1);
    for (unsigned int side = 0; side < 2 * dim; ++side)
      if (scene.flow_sides[side].prescribed_pressure)
        {
          scene.flow_sides[side].value->set_time(time);
          VectorTools::interpolate_boundary_values(
            mapping, dofs, side, *scene.flow_sides[side].value, constraints);
        }
    if (!crack_nodes.empty())
      {
        const double p_crack = scene.crack_pressure->value(Point<1>(time));
        for (const auto dof : crack_nodes)
          if (!constraints.is_constrained(dof))
            {
              constraints.add_line(dof);
              constraints.set_inhomogeneity(dof, p_crack);
            }
      }
    constraints.close();
  }

  template <int dim>
  void
  DarcyFlow<dim>::set_crack_nodes(std::vector<types::global_dof_index> nodes)
  {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const bool changed = nodes != crack_nodes;
    // Every rank rebuilds its matrix if any rank's set changed.
    crack_nodes_changed =
      crack_nodes_changed || Utilities::MPI::max(changed ? 1 : 0, comm) == 1;
    crack_nodes = std::move(nodes);
  }

  template <int dim>
  void
  DarcyFlow<dim>::add_boundary_inflow(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    const double                                          time,
    const double                                          dt,
    FEFaceValues<dim>                                    &face_values,
    Vector<double>                                       &local) const
  {
    const double theta = prm.time.theta;
    for (const auto &face : cell->face_iterators())
      if (face->at_boundary() &&
          !scene.flow_sides[face->boundary_id()].prescribed_pressure &&
          !scene.flow_sides[face->boundary_id()].is_zero)
        {
          auto &g = *scene.flow_sides[face->boundary_id()].value;
          face_values.reinit(cell, face);
          for (const unsigned int q : face_values.quadrature_point_indices())
            {
              const Point<dim> &x = face_values.quadrature_point(q);
              g.set_time(time + dt);
              const double g_new = g.value(x);
              g.set_time(time);
              const double g_old  = g.value(x);
              const double inflow = dt * (theta * g_new + (1 - theta) * g_old);
              for (unsigned int i = 0; i < local.size(); ++i)
                local(i) +=
                  inflow * face_values.shape_value(i, q) * face_values.JxW(q);
            }
        }
  }

  template <int dim>
  double
  DarcyFlow<dim>::source_volume(const unsigned int source,
                                const double       time,
                                const double       dt) const
  {
    const double theta = prm.time.theta;
    const auto  &rate  = *scene.sources[source].rate;
    return dt * (theta * rate.value(Point<1>(time + dt)) +
                 (1 - theta) * rate.value(Point<1>(time)));
  }

  template <int dim>
  void
  DarcyFlow<dim>::set_fixed_stress_compliance(const double compliance)
  {
    fixed_stress_compliance = compliance;
    matrix_dt               = -1; // the matrix changes
  }

  template <int dim>
  void
  DarcyFlow<dim>::set_fixed_stress_crack_compliance(const double compliance)
  {
    if (compliance != fixed_stress_crack_compliance)
      matrix_dt = -1; // the matrix changes
    fixed_stress_crack_compliance = compliance;
  }

  // Rodrigo, Gaspar, Hu and Zikatanov (2016): with equal-order u and p the
  // discrete undrained Schur complement Q^T K^{-1} Q misses the
  // checkerboard mode of p (doc/theory.md section 7); beta_s L restores it.
  // In 1-D and for a 1-D mode of Q1, beta_s = alpha^2 h^2/(4 (lambda +
  // 2 mu)) makes Q^T K^{-1} Q + beta_s L equal to alpha^2/(lambda + 2 mu)
  // times the lumped mass, the continuum's undrained response.
  template <int dim>
  void
  DarcyFlow<dim>::enable_pressure_stabilisation(const bool automatically)
  {
    const auto choice = prm.flow.pressure_stabilisation;
    if (choice == PressureStabilisation::none ||
        (choice == PressureStabilisation::automatic && !automatically))
      return;
    stabilisation_compliance =
      1. /
      (4. * (lame_lambda(prm.material) + 2. * shear_modulus(prm.material)));
    matrix_dt = -1; // the matrix changes
  }

  template <int dim>
  double
  DarcyFlow<dim>::stabilisation_coefficient(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    const ElementProperties                              &element) const
  {
    if (stabilisation_compliance == 0)
      return 0;
    // h of a square (cube) cell: its side. The rock's share (1 - chi_f)
    // only: a crack's conductance keeps its pressure smooth, and there the
    // term's volume, beta_s L dp, would be fluid missing from the crack's
    // opening (3 % of the sealed crack's volume at dx = 0.01).
    const double h     = std::pow(cell->measure(), 1. / dim);
    const double alpha = BiotCouplingMatrix<dim>::biot_coefficient(element);
    return stabilisation_compliance * (1 - element.crack_share) * alpha *
           alpha * h * h;
  }

  template <int dim>
  double
  DarcyFlow<dim>::fixed_stress_storage(const ElementProperties &element) const
  {
    if (fixed_stress_compliance == 0)
      return 0;
    const double alpha = BiotCouplingMatrix<dim>::biot_coefficient(element);
    return fixed_stress_compliance * alpha * alpha +
           element.crack_share * fixed_stress_crack_compliance;
  }

  template <int dim>
  void
  DarcyFlow<dim>::assemble(const double                           time,
                           const double                           dt,
                           const DamagePermeabilityCoupling<dim> &coupling,
                           const bool                             with_matrix,
                           const FixedStressTerms                &terms)
  {
    const double       theta = prm.time.theta;
    const double       mu_w  = prm.material.fluid_viscosity;
    const unsigned int n     = fe.n_dofs_per_cell();

    if (with_matrix)
      system_matrix = 0;
    if (terms.mass)
      fixed_stress_mass = 0;
    system_rhs = 0;

    const MappingQ<dim>                  mapping(1);
    const QGauss<dim - 1>                face_quadrature(2);
    FEFaceValues<dim>                    face_values(mapping,
                                  fe,
                                  face_quadrature,
                                  update_values | update_quadrature_points |
                                    update_JxW_values);
    FullMatrix<double>                   A(n, n), B(n, n), beta_mass(n, n);
    Vector<double>                       local_rhs(n), local_old(n);
    std::vector<types::global_dof_index> dof_indices(n);

    const double *p_old_local = old_solution.trilinos_vector()[0];
    const double *p_k =
      terms.iterate ? terms.iterate->trilinos_vector()[0] : nullptr;
    const int *lid = cell_local_indices.data();
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto  &p = coupling[cell->active_cell_index()];
          const double s = p.storage, h = p.permeability / mu_w;
          const double beta = fixed_stress_storage(p);
          // beta_s L (p^{n+1} - p^n): in both A and B.
          const double beta_s = stabilisation_coefficient(cell, p);
          const auto &[mass, stiffness, lumped] = cell_matrices(cell);
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              {
                A(i, j) = (s + beta) * mass(i, j) +
                          (theta * dt * h + beta_s) * stiffness(i, j);
                B(i, j) = s * mass(i, j) +
                          (beta_s - (1 - theta) * dt * h) * stiffness(i, j);
              }
          cell->get_dof_indices(dof_indices);
          for (unsigned int i = 0; i < n; ++i)
            local_old(i) = p_old_local[lid[i]];
          B.vmult(local_rhs, local_old);
          if (beta > 0 && p_k)
            // + beta M p^k.
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j < n; ++j)
                local_rhs(i) += beta * mass(i, j) * p_k[lid[j]];
          if (beta > 0 && terms.mass)
            {
              beta_mass.equ(beta, mass);
              fixed_stress_mass.add(dof_indices, beta_mass);
            }
          lid += n;

          // Inflow through flux sides, theta-weighted in time.
          add_boundary_inflow(cell, time, dt, face_values, local_rhs);

          if (with_matrix)
            constraints.distribute_local_to_global(
              A, local_rhs, dof_indices, system_matrix, system_rhs);
          else
            constraints.distribute_local_to_global(local_rhs,
                                                   dof_indices,
                                                   system_rhs,
                                                   A);
        }

    for (const auto &source : source_points->points_on_this_rank())
      {
        const double   q = source_volume(source.point, time, dt);
        Vector<double> local(n);
        for (unsigned int i = 0; i < n; ++i)
          local(i) = q * source.shape_values[i];
        constraints.distribute_local_to_global(local,
                                               source.dof_indices,
                                               system_rhs);
      }

    if (with_matrix)
      system_matrix.compress(VectorOperation::add);
    if (terms.mass)
      fixed_stress_mass.compress(VectorOperation::add);
    system_rhs.compress(VectorOperation::add);
  }

  template <int dim>
  unsigned int
  DarcyFlow<dim>::solve(const TrilinosWrappers::MPI::Vector &initial_guess)
  {
    // The constrained rows of the system read 0 = 0 (deal.II leaves the
    // right-hand side zero there, distribute() sets the values): the
    // guess is zero on them.
    TrilinosWrappers::MPI::Vector x(owned, comm);
    x = initial_guess;
    constraints.set_zero(x);
    const double  rhs_norm = system_rhs.l2_norm();
    SolverControl control(prm.linear_solver.max_iterations,
                          prm.linear_solver.relative_tolerance * rhs_norm,
                          false,
                          false);
    unsigned int  iterations = 0;
    if (rhs_norm == 0)
      // Nothing drives the flow (a dry scene): p = 0 exactly. A Krylov
      // solver would break down on the relative tolerance 0.
      x = 0;
    else if (prm.linear_solver.type == LinearSolverType::direct)
      {
        if (!direct)
          {
            direct = std::make_unique<TrilinosWrappers::SolverDirect>(
              direct_control,
              TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                             "Amesos_Klu"));
            const auto scope = section(timer, "flow: preconditioner set-up");
            direct->initialize(system_matrix);
          }
        direct->solve(x, system_rhs);
      }
    else
      {
        if (!amg)
          {
            amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
            TrilinosWrappers::PreconditionAMG::AdditionalData data;
            data.elliptic              = true;
            data.higher_order_elements = false;
            data.smoother_sweeps       = 2;
            data.aggregation_threshold = 0.02;
            const auto scope = section(timer, "flow: preconditioner set-up");
            Teuchos::ParameterList              ml_list;
            std::unique_ptr<Epetra_MultiVector> modes;
            data.set_parameters(ml_list, modes, system_matrix);
            if (prm.linear_solver.type == LinearSolverType::cg_amg_low_memory)
              {
                // Plain (unsmoothed) aggregation keeps the prolongators at
                // one entry per row and the coarse operators sparse; a
                // W-cycle makes up part of the weaker coarse correction.
                // Measured at 1M unknowns: 15 % less peak memory, 3x the CG
                // iterations, about 20 % more time (doc/benchmarks.md).
                ml_list.set("aggregation: damping factor", 0.);
                ml_list.set("prec type", "MGW");
              }
            amg->initialize(system_matrix, ml_list);
          }
        const auto                 scope = section(timer, "flow: CG");
        TrilinosWrappers::SolverCG cg(control);
        cg.solve(system_matrix, x, system_rhs, *amg);
        iterations = control.last_step();
      }
    constraints.distribute(x);
    solution = x;
    return iterations;
  }

  template <int dim>
  unsigned int
  DarcyFlow<dim>::solve_step(const TrilinosWrappers::MPI::Vector &initial_guess,
                             const double                         time)
  {
    try
      {
        return solve(initial_guess);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        std::ostringstream message;
        message << "the pressure solver (" << name_of(prm.linear_solver.type)
                << ") did not converge at t = " << time << " s: residual "
                << e.last_residual << " after " << e.last_step
                << " iterations (tolerance "
                << prm.linear_solver.relative_tolerance
                << " relative); raise 'Linear solver/Maximum iterations' or "
                   "try 'Type = direct'";
        throw NumericalError(message.str());
      }
    catch (const ExceptionBase &e)
      {
        // AztecOO reports breakdowns (error codes) this way.
        std::ostringstream info;
        e.print_info(info);
        throw NumericalError(
          "the pressure solver (" + name_of(prm.linear_solver.type) +
          ") failed at t = " + std::to_string(time) + " s: " + info.str());
      }
  }

  template <int dim>
  void
  DarcyFlow<dim>::check_finite(const double time) const
  {
    // A scan of the local (owned and ghost) entries is cheap; the search for
    // the place only runs on failure.
    const auto &local  = solution.trilinos_vector();
    bool        finite = true;
    for (int k = 0; k < local.MyLength(); ++k)
      finite = finite && std::isfinite(local[0][k]);
    if (Utilities::MPI::min(finite ? 1 : 0, comm) == 1)
      return;
    bool                bad = false;
    Point<dim>          where;
    const MappingQ<dim> mapping(1);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned() && !bad)
        for (const unsigned int v : cell->vertex_indices())
          if (!std::isfinite(solution[cell->vertex_dof_index(v, 0)]))
            {
              bad   = true;
              where = cell->vertex(v);
              break;
            }
    std::ostringstream message;
    message << "the pressure is not finite at t = " << time << " s";
    if (bad)
      message << ", first at node (" << where << ")";
    throw NumericalError(message.str());
  }

  template <int dim>
  bool
  DarcyFlow<dim>::assemble_step(const double                           time,
                                const double                           dt,
                                const DamagePermeabilityCoupling<dim> &coupling,
                                const bool properties_changed)
  {
    // p^k = p^n in the fixed-stress term, should beta be set.
    return prepare_step(
      time, dt, coupling, properties_changed, {&old_solution, false});
  }

  template <int dim>
  bool
  DarcyFlow<dim>::prepare_step(const double                           time,
                               const double                           dt,
                               const DamagePermeabilityCoupling<dim> &coupling,
                               const bool              properties_changed,
                               const FixedStressTerms &terms)
  {
    old_solution = solution;
    {
      const auto scope = section(timer, "flow: constraints");
      make_constraints(time + dt);
    }
    const bool with_matrix =
      properties_changed || crack_nodes_changed || dt != matrix_dt;
    crack_nodes_changed = false;
    {
      const auto scope = section(timer, "flow: assembly");
      // M_beta goes with the matrix (and its scale).
      assemble(time,
               dt,
               coupling,
               with_matrix,
               {terms.iterate, with_matrix && terms.mass});
    }
    if (with_matrix)
      {
        // ML's aggregation and smoothers have absolute thresholds: with
        // entries of size k/mu ~ 1e-9 its V-cycle degrades (CG iterations
        // 18, 29, 50 on 250^2, 500^2, 1000^2 instead of about 10). Scaling
        // the system by its mean diagonal changes nothing else.
        double diagonal_sum = 0;
        for (const auto i : owned)
          diagonal_sum += std::abs(system_matrix.diag_element(i));
        matrix_scale = Utilities::MPI::sum(diagonal_sum, comm) / dofs.n_dofs();
        if (!(matrix_scale > 0) || !std::isfinite(matrix_scale))
          {
            std::ostringstream message;
            message << "the pressure matrix has a mean diagonal of "
                    << matrix_scale << " at t = " << time + dt
                    << " s: check storage and permeability";
            throw NumericalError(message.str());
          }
        system_matrix /= matrix_scale;
        if (terms.mass)
          fixed_stress_mass /= matrix_scale;
        fixed_stress_mass_current = terms.mass;
        amg.reset();
        direct.reset();
        matrix_dt = dt;
      }
    system_rhs /= matrix_scale;
    return with_matrix;
  }

  template <int dim>
  typename DarcyFlow<dim>::StepReport
  DarcyFlow<dim>::complete_step(
    const TrilinosWrappers::MPI::Vector   &p,
    const double                           time,
    const double                           dt,
    const DamagePermeabilityCoupling<dim> &coupling,
    const TrilinosWrappers::MPI::Vector   *skeleton_change)
  {
    if (&p != &solution)
      solution = p;
    const auto scope = section(timer, "flow: checks and balance");
    check_finite(time + dt);
    return balance(time, dt, coupling, skeleton_change);
  }

  template <int dim>
  typename DarcyFlow<dim>::StepReport
  DarcyFlow<dim>::advance_with_iterate(
    const double                           time,
    const double                           dt,
    const DamagePermeabilityCoupling<dim> &coupling,
    const bool                             properties_changed,
    const TrilinosWrappers::MPI::Vector   *skeleton_change,
    const TrilinosWrappers::MPI::Vector   *iterate)
  {
    // p^k = p^n in the fixed-stress term if none is given.
    prepare_step(time,
                 dt,
                 coupling,
                 properties_changed,
                 {iterate ? iterate : &old_solution, false});
    if (skeleton_change)
      {
        // Prescribed rows keep their values: only the free rows see it.
        TrilinosWrappers::MPI::Vector free_part(*skeleton_change);
        constraints.set_zero(free_part);
        system_rhs.add(-1. / matrix_scale, free_part);
      }
    const unsigned int iterations = solve_step(old_solution, time + dt);
    StepReport         report =
      complete_step(solution, time, dt, coupling, skeleton_change);
    report.linear_iterations = iterations;
    return report;
  }

  template <int dim>
  void
  DarcyFlow<dim>::begin_coupled_step(
    const double                           time,
    const double                           dt,
    const DamagePermeabilityCoupling<dim> &coupling,
    const bool                             properties_changed)
  {
    if (fixed_stress_mass.m() == 0)
      {
        // All couplings, the constrained DoFs' too: the free rows of
        // M_beta p^k take p^k on them, as the cell loop's beta M p^k did.
        TrilinosWrappers::SparsityPattern pattern(owned, owned, relevant, comm);
        DoFTools::make_sparsity_pattern(dofs, pattern);
        pattern.compress();
        fixed_stress_mass.reinit(pattern);
        coupled_rhs.reinit(owned, comm);
        iterate_owned.reinit(owned, comm);
        fixed_stress_rhs.reinit(owned, comm);
      }
    prepare_step(time,
                 dt,
                 coupling,
                 properties_changed || !fixed_stress_mass_current,
                 {nullptr, true});
    coupled_rhs      = system_rhs;
    coupled_step_end = time + dt;
  }

  template <int dim>
  unsigned int
  DarcyFlow<dim>::solve_coupled_iterate(
    const TrilinosWrappers::MPI::Vector &fixed_stress_iterate,
    const TrilinosWrappers::MPI::Vector &skeleton_change)
  {
    {
      // begin_coupled_step()'s right-hand side + the free rows of
      // beta M p^k - skeleton_change, all divided by matrix_scale (M_beta
      // already is): advance()'s right-hand side to round-off (4e-16 of
      // its largest entry on tests/scenes/fluid_driven_small.prm).
      const auto scope = section(timer, "flow: fixed-stress right-hand side");
      iterate_owned    = fixed_stress_iterate;
      fixed_stress_mass.vmult(fixed_stress_rhs, iterate_owned);
      fixed_stress_rhs.add(-1. / matrix_scale, skeleton_change);
      if (hanging_rows) // M_beta was assembled without the constraints
        hanging_rows->condense(fixed_stress_rhs);
      constraints.set_zero(fixed_stress_rhs);
      system_rhs = coupled_rhs;
      system_rhs += fixed_stress_rhs;
    }
    const unsigned int iterations =
      solve_step(fixed_stress_iterate, coupled_step_end);
    const auto scope = section(timer, "flow: checks and balance");
    check_finite(coupled_step_end);
    return iterations;
  }

  template <int dim>
  void
  DarcyFlow<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    checkpoint.node_field("flow/pressure", solution);
    checkpoint.node_field("flow/old pressure", old_solution);
  }

  template class DarcyFlow<2>;
  template class DarcyFlow<3>;
} // namespace hfpd
