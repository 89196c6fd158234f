#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <hfpd/errors.h>
#include <hfpd/peridynamics/newton_amg_solver.h>
#include <hfpd/timer_section.h>

#include <Teuchos_ParameterList.hpp>
#include <ml_MultiLevelPreconditioner.h>

#include <cmath>
#include <chrono>
#include <iostream>
static double now(){return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();}

namespace hfpd
{
  template <int dim>
  NewtonAmgSolver<dim>::NewtonAmgSolver(QuasiStaticSolver<dim> &problem)
    : problem(problem)
  {}

  template <int dim>
  void
  NewtonAmgSolver<dim>::make_pattern()
  {
    const auto &solid  = problem.peridynamic_solid();
    const auto &owned  = solid.node_dof_handler().locally_owned_dofs();
    const auto  first  = owned.n_elements() ? owned.nth_index_in_set(0) : 0;
    owned_dofs         = IndexSet(dim * owned.size());
    owned_dofs.add_range(dim * first, dim * (first + owned.n_elements()));
    TrilinosWrappers::SparsityPattern pattern(owned_dofs,
                                              solid.communicator());
    std::vector<std::int32_t> columns, slot(solid.n_local_nodes(), -1);
    std::vector<types::global_dof_index> indices;
    double t0=now(), ta=0, tb=0;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        double q0=now();
        problem.force_state().tangent_pattern(i, columns, slot);
        indices.clear();
        for (const auto k : columns)
          for (unsigned int e = 0; e < dim; ++e)
            indices.push_back(dim * solid.global_index[k] + e);
        std::sort(indices.begin(), indices.end());
        double q1=now(); ta+=q1-q0;
        for (unsigned int r = 0; r < dim; ++r)
          pattern.add_entries(dim * solid.global_index[i] + r,
                              indices.begin(),
                              indices.end(),
                              true);
        tb+=now()-q1;
      }
    double t1=now();
    pattern.compress();
    double t2=now();
    matrix.reinit(pattern);
    double t3=now();
    std::cerr<<"pattern: rows "<<ta<<" insert "<<tb<<" loop "<<t1-t0<<" compress "<<t2-t1<<" reinit "<<t3-t2<<std::endl;
    has_pattern = true;
  }

  // Frozen components get an identity row (scaled like the diagonal) and a
  // zero column, which keeps K symmetric positive definite.
  template <int dim>
  void
  NewtonAmgSolver<dim>::assemble()
  {
    const auto &solid  = problem.peridynamic_solid();
    const auto &frozen = problem.frozen();
    double z0=now();
    matrix             = 0;
    std::cerr<<"zero "<<now()-z0<<std::endl;
    std::vector<std::int32_t> columns, slot(solid.n_local_nodes(), -1);
    std::vector<double>       blocks, values;
    std::vector<types::global_dof_index> indices;
    // A typical diagonal entry, for the identity rows of nodes without
    // intact bonds: b V_i^2 / dx^2 times the family's weight.
    const double dx        = solid.scene_of().dx;
    const double reference = problem.force_state().b *
                             std::pow(dx, dim) / (dx * dx);
    double t0=now(), ta=0;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        double q0=now();
        problem.force_state().tangent_row(i, columns, blocks, slot);
        ta+=now()-q0;
        for (unsigned int r = 0; r < dim; ++r)
          {
            const auto row = dim * solid.global_index[i] + r;
            if (frozen[dim * i + r])
              {
                const double diagonal = blocks[r * dim + r]; // slot 0 is i
                matrix.set(row, row, diagonal > 0 ? diagonal : reference);
                continue;
              }
            indices.clear();
            values.clear();
            for (std::size_t s = 0; s < columns.size(); ++s)
              for (unsigned int e = 0; e < dim; ++e)
                if (!frozen[dim * columns[s] + e])
                  {
                    indices.push_back(dim * solid.global_index[columns[s]] + e);
                    values.push_back(blocks[dim * dim * s + r * dim + e]);
                  }
            matrix.set(row, indices.size(), indices.data(), values.data());
          }
      }
    double t1=now();
    matrix.compress(VectorOperation::insert);
    std::cerr<<"assemble: rows "<<ta<<" loop "<<t1-t0<<" compress "<<now()-t1<<std::endl;
  }

  // ML smoothed aggregation with the rigid-body modes as its null space:
  // deal.II 9.4's constant_modes give the translations only, so the
  // Teuchos::ParameterList interface is used to pass the rotations too.
  template <int dim>
  void
  NewtonAmgSolver<dim>::build_preconditioner()
  {
    const auto       &solid   = problem.peridynamic_solid();
    const std::size_t n_owned = solid.n_owned_nodes();
    const unsigned int n_modes = (dim == 2 ? 3 : 6);
    const std::size_t n_rows   = dim * n_owned;
    null_space.assign(n_modes * n_rows, 0.);
    const auto &owned = solid.node_dof_handler().locally_owned_dofs();
    const auto  first = owned.n_elements() ? owned.nth_index_in_set(0) : 0;
    Point<dim>  centre;
    for (unsigned int d = 0; d < dim; ++d)
      centre[d] = 0.5 * (solid.scene_of().lower_left[d] +
                         solid.scene_of().upper_right[d]);
    for (std::size_t i = 0; i < n_owned; ++i)
      {
        // The row of node i in the matrix's local numbering.
        const std::size_t row = dim * (solid.global_index[i] - first);
        const Tensor<1, dim> x = solid.position[i] - centre;
        for (unsigned int d = 0; d < dim; ++d)
          null_space[d * n_rows + row + d] = 1;
        if (dim == 2)
          {
            null_space[2 * n_rows + row + 0] = -x[1];
            null_space[2 * n_rows + row + 1] = x[0];
          }
        else
          for (unsigned int a = 0; a < 3; ++a)
            {
              // Rotation about axis a: e_a x x.
              const unsigned int b2 = (a + 1) % 3, c2 = (a + 2) % 3;
              null_space[(3 + a) * n_rows + row + b2] = -x[c2];
              null_space[(3 + a) * n_rows + row + c2] = x[b2];
            }
      }
    Teuchos::ParameterList list;
    ML_Epetra::SetDefaults("SA", list);
    list.set("aggregation: type", "Uncoupled");
    list.set("smoother: type", "Chebyshev");
    // Degree-1 Chebyshev: the wide PD stencil makes each smoothing sweep
    // as dear as a matrix-vector product, and a second degree did not cut
    // the CG iterations on Ex. 3 (22 either way; 1.6x the time).
    list.set("smoother: sweeps", 1);
    list.set("coarse: type", "Amesos-KLU");
    list.set("coarse: max size", 2000);
    list.set("aggregation: threshold", 0.0);
    list.set("ML output", 0);
    list.set("PDE equations", dim);
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", static_cast<int>(n_modes));
    list.set("null space: vectors", null_space.data());
    amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
    amg->initialize(matrix, list);
  }

  template <int dim>
  typename NewtonAmgSolver<dim>::Result
  NewtonAmgSolver<dim>::solve(std::vector<double> &u,
                              const double         scale,
                              const unsigned int   step,
                              const double         t)
  {
    const auto       &solid   = problem.peridynamic_solid();
    const std::size_t n_owned = solid.n_owned_nodes();
    const double      tol     = problem.parameters().solid.residual_tolerance;
    Result            result;
    std::vector<double> r;
    result.residual = problem.residual(u, r);
    while (result.residual > tol * scale)
      {
        if (result.iterations == problem.parameters().solid.max_newton_iterations)
          throw NumericalError(
            "solid (Newton), step " + std::to_string(step) + ", t = " +
            std::to_string(t) + ": |r|/|r_0| = " +
            std::to_string(result.residual / scale) + " after " +
            std::to_string(result.iterations) +
            " Newton steps ('Solid/Maximum Newton iterations'); tolerance " +
            std::to_string(tol) + ".");
        if (!has_pattern)
          {
            const auto scope = section(problem.timer, "solid: tangent pattern");
            make_pattern();
          }
        if (problem.tangent_changed || !amg)
          {
            {
              const auto scope = section(problem.timer, "solid: tangent assembly");
              assemble();
            }
            const auto scope = section(problem.timer, "solid: AMG set-up");
            build_preconditioner();
            problem.tangent_changed = false;
          }
        TrilinosWrappers::MPI::Vector rhs(owned_dofs, solid.communicator()),
          increment(owned_dofs, solid.communicator());
        for (std::size_t i = 0; i < n_owned; ++i)
          for (unsigned int d = 0; d < dim; ++d)
            rhs[dim * solid.global_index[i] + d] = r[dim * i + d];
        rhs.compress(VectorOperation::insert);
        // The linear solve only needs to beat the Newton tolerance.
        SolverControl control(problem.parameters().solid.max_cg_iterations,
                              0.1 * tol * scale,
                              false,
                              false);
        TrilinosWrappers::SolverCG cg(control);
        try
          {
            const auto scope = section(problem.timer, "solid: CG");
            cg.solve(matrix, increment, rhs, *amg);
          }
        catch (const std::exception &)
          {
            throw NumericalError(
              "solid (Newton), step " + std::to_string(step) + ", t = " +
              std::to_string(t) + ": CG did not reach |r| <= " +
              std::to_string(0.1 * tol * scale) + " in " +
              std::to_string(control.last_step()) +
              " iterations ('Solid/Maximum CG iterations'); last |r| = " +
              std::to_string(control.last_value()) + ".");
          }
        result.linear_iterations += control.last_step();
        for (std::size_t i = 0; i < n_owned; ++i)
          for (unsigned int d = 0; d < dim; ++d)
            u[dim * i + d] += increment[dim * solid.global_index[i] + d];
        problem.set_owned(u);
        ++result.iterations;
        result.residual = problem.residual(u, r);
        if (!std::isfinite(result.residual))
          throw NumericalError("solid (Newton), step " + std::to_string(step) +
                               ", t = " + std::to_string(t) +
                               ": the residual is not finite.");
      }
    return result;
  }

  template <int dim>
  std::size_t
  NewtonAmgSolver<dim>::memory_consumption() const
  {
    return matrix.memory_consumption() + null_space.size() * sizeof(double);
  }

  template class NewtonAmgSolver<2>;
  template class NewtonAmgSolver<3>;
} // namespace hfpd
