#include <deal.II/base/parallel.h>
#include <deal.II/base/thread_local_storage.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <hfpd/errors.h>
#include <hfpd/linear_algebra/interleaved_numbering.h>
#include <hfpd/peridynamics/hanging_vertices.h>
#include <hfpd/peridynamics/newton_amg_solver.h>
#include <hfpd/timer_section.h>

#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <cmath>
#include <malloc.h> // malloc_trim (glibc)
#include <ml_MultiLevelPreconditioner.h>
#include <unordered_map>

namespace hfpd
{
  template <int dim>
  NewtonAmgSolver<dim>::NewtonAmgSolver(QuasiStaticSolver<dim> &problem)
    : problem(problem)
    , matrix_free(problem.parameters().solid.newton_operator ==
                  NewtonOperator::matrix_free)
    , reuse(problem.parameters().solid.multigrid_reuse,
            problem.parameters().solid.multigrid_reuse_factor)
  {
    // The assembled operator is the matrix the hierarchy is built on (or,
    // on a graded mesh, its condensed copy, which each assembly replaces):
    // a kept hierarchy would need a second matrix.
    if (!matrix_free && problem.parameters().solid.reuses_multigrid())
      throw InputError(
        "entry 'Solid/Multigrid reuse' keeps the multigrid, which needs "
        "'Solid/Newton operator' = matrix free (the CG applies the current "
        "tangent without the matrix the kept multigrid was built on); use "
        "'rebuild every time' with 'assembled'.");
    if (matrix_free)
      tangent = std::make_unique<OsbTangentOperator<dim>>(problem);
  }

  template <int dim>
  NewtonAmgSolver<dim>::~NewtonAmgSolver() = default;

  namespace
  {
    // Nodes whose pattern rows are built in parallel before being inserted
    // serially (Epetra insertion is not thread-safe): bounds the row buffers
    // to a few MB while keeping the threads busy.
    constexpr std::size_t pattern_chunk = 2048;
  } // namespace

  // Node i couples to the same nodes in each of its dim rows, so one sorted
  // DoF list serves them all.
  template <int dim>
  void
  NewtonAmgSolver<dim>::make_pattern()
  {
    const auto       &solid   = problem.peridynamic_solid();
    const auto       &forces  = problem.force_state();
    const std::size_t n_owned = solid.n_owned_nodes();
    const auto       &owned   = solid.node_dof_handler().locally_owned_dofs();
    owned_dofs                = interleaved_owned(owned, dim);
    // No row lengths: each row is inserted once, so Epetra allocates it once
    // anyway (and the overload taking a vector of row lengths reads one entry
    // past its buffer in deal.II 9.4.1).
    TrilinosWrappers::SparsityPattern pattern(owned_dofs, solid.communicator());
    Threads::ThreadLocalStorage<std::vector<std::int32_t>> slots(
      std::vector<std::int32_t>(solid.n_local_nodes(), -1));
    std::vector<std::vector<types::global_dof_index>> rows(
      std::min(pattern_chunk, n_owned));
    for (std::size_t chunk = 0; chunk < n_owned; chunk += pattern_chunk)
      {
        const std::size_t end = std::min(chunk + pattern_chunk, n_owned);
        parallel::apply_to_subranges(
          chunk,
          end,
          [&](const std::size_t begin, const std::size_t end) {
            auto                                &slot = slots.get();
            std::vector<std::int32_t>            columns;
            std::vector<types::global_dof_index> nodes;
            for (std::size_t i = begin; i < end; ++i)
              {
                forces.tangent_pattern(i, columns, slot, !matrix_free);
                // Sort the nodes, not the dim times as many DoFs.
                nodes.clear();
                for (const auto k : columns)
                  nodes.push_back(solid.global_index[k]);
                std::sort(nodes.begin(), nodes.end());
                auto &row = rows[i - chunk];
                row.clear();
                for (const auto g : nodes)
                  for (unsigned int e = 0; e < dim; ++e)
                    row.push_back(dim * g + e);
              }
          },
          64);
        for (std::size_t i = chunk; i < end; ++i)
          for (unsigned int r = 0; r < dim; ++r)
            pattern.add_entries(dim * solid.global_index[i] + r,
                                rows[i - chunk].begin(),
                                rows[i - chunk].end(),
                                true);
      }
    rows = {}; // before the matrix values are allocated
    pattern.compress();
    matrix.reinit(pattern);
    // assemble() writes into the rows directly and needs the local column
    // of each local DoF.
    const auto &K = matrix.trilinos_matrix();
    local_column.resize(dim * solid.n_local_nodes());
    for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
      for (unsigned int e = 0; e < dim; ++e)
        local_column[dim * k + e] =
          K.LCID(static_cast<int>(dim * solid.global_index[k] + e));
    pattern_zone_revision = problem.zone_revision();
    if (const auto *hanging = problem.hanging_vertices())
      {
        // A parent whose component is prescribed takes no share: its
        // increment is zero. The parents are local (they are vertices of
        // the cells around the hanging vertex, which its row needs), and
        // their prescribed components do not change during a run (fixed
        // sides; the detached nodes lie in the PD zone, which no hanging
        // vertex is near).
        std::unordered_map<types::global_dof_index, std::size_t> local;
        for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
          local[solid.global_index[k]] = k;
        const auto &columns = problem.frozen_columns();
        hanging->condensation_rows().prolongation(
          [&](const auto j) {
            return columns[dim * local.at(j / dim) + j % dim];
          },
          prolongation);
      }
  }

  // The pattern is fixed, so the values are written straight into the rows
  // of the Epetra matrix (as deal.II's clear_row() does), in parallel since
  // the rows are disjoint, instead of through set(), which is serial and
  // searches each column in its row. Frozen components get an identity row
  // (scaled like the diagonal) and a zero column, which keeps K symmetric
  // positive definite. On a graded mesh a hanging vertex's rows and columns
  // are assembled as they are and then condensed (P^T K P), as the
  // residual and the matrix-free product are: with identity rows instead
  // the multigrid sees the hanging vertices as fixed, and GMRES takes 64
  // iterations against 23 on the uniform mesh (Ex. 3, mesh 1; 21 with
  // the condensed matrix).
  template <int dim>
  void
  NewtonAmgSolver<dim>::assemble()
  {
    const auto       &solid   = problem.peridynamic_solid();
    const auto       &forces  = problem.force_state();
    const auto       &frozen  = problem.frozen();
    const auto       &columns = problem.frozen_columns();
    const auto       *hanging = problem.hanging_vertices();
    const std::size_t n_owned = solid.n_owned_nodes();
    const auto       &owned   = solid.node_dof_handler().locally_owned_dofs();
    const auto        first   = first_owned(owned);
    // A typical diagonal entry, for the identity rows of nodes without
    // intact bonds: b V_i^2 / dx^2 times the family's weight.
    const double dx        = solid.scene_of().dx;
    const double reference = forces.b * std::pow(dx, dim) / (dx * dx);
    // Entries that are not written below (broken bonds, frozen rows and
    // columns) are zero.
    matrix        = 0;
    const auto &K = matrix.trilinos_matrix();
    struct Scratch
    {
      std::vector<std::int32_t> columns, slot;
      std::vector<double>       blocks;
      // Position in the current row of each local column.
      std::vector<int> position;
    };
    Scratch prototype;
    prototype.slot.assign(solid.n_local_nodes(), -1);
    prototype.position.assign(K.NumMyCols(), -1);
    Threads::ThreadLocalStorage<Scratch> scratch(prototype);
    parallel::apply_to_subranges(
      0,
      n_owned,
      [&](const std::size_t begin, const std::size_t end) {
        auto &s = scratch.get();
        for (std::size_t i = begin; i < end; ++i)
          {
            forces.tangent_row(i, s.columns, s.blocks, s.slot, !matrix_free);
            for (unsigned int r = 0; r < dim; ++r)
              {
                int       n_entries;
                double   *values;
                int      *indices;
                const int ierr =
                  K.ExtractMyRowView(dim * (solid.global_index[i] - first) + r,
                                     n_entries,
                                     values,
                                     indices);
                AssertThrow(ierr == 0, ExcTrilinosError(ierr));
                for (int p = 0; p < n_entries; ++p)
                  s.position[indices[p]] = p;
                const auto value = [&](const std::size_t dof) -> double & {
                  const int column = local_column[dof];
                  Assert(column >= 0 && indices[s.position[column]] == column,
                         ExcInternalError());
                  return values[s.position[column]];
                };
                if (frozen[dim * i + r] &&
                    !(hanging != nullptr && hanging->hanging()[i]))
                  {
                    const double diagonal =
                      s.blocks[r * dim + r]; // slot 0 is i
                    value(dim * i + r) = diagonal > 0 ? diagonal : reference;
                    continue;
                  }
                for (std::size_t c = 0; c < s.columns.size(); ++c)
                  for (unsigned int e = 0; e < dim; ++e)
                    if (!columns[dim * s.columns[c] + e])
                      value(dim * s.columns[c] + e) =
                        s.blocks[dim * dim * c + r * dim + e];
              }
          }
      },
      256);
    if (hanging != nullptr)
      hanging->condensation_rows().condense_matrix(prolongation,
                                                   matrix,
                                                   condensed);
    if (matrix_free)
      {
        TrilinosWrappers::MPI::Vector diagonal(owned_dofs,
                                               solid.communicator());
        for (const auto g : owned_dofs)
          diagonal[g] = matrix.diag_element(g);
        diagonal.compress(VectorOperation::insert);
        tangent->set_frozen_diagonal(diagonal);
      }
  }

  // ML smoothed aggregation with the rigid-body modes as its null space:
  // deal.II 9.4's constant_modes give the translations only, so the
  // Teuchos::ParameterList interface is used to pass the rotations too.
  template <int dim>
  void
  NewtonAmgSolver<dim>::build_preconditioner()
  {
    const auto        &solid   = problem.peridynamic_solid();
    const std::size_t  n_owned = solid.n_owned_nodes();
    const unsigned int n_modes = (dim == 2 ? 3 : 6);
    const std::size_t  n_rows  = dim * n_owned;
    null_space.assign(n_modes * n_rows, 0.);
    const auto &owned = solid.node_dof_handler().locally_owned_dofs();
    const auto  first = first_owned(owned);
    Point<dim>  centre;
    for (unsigned int d = 0; d < dim; ++d)
      centre[d] = 0.5 * (solid.scene_of().lower_left[d] +
                         solid.scene_of().upper_right[d]);
    for (std::size_t i = 0; i < n_owned; ++i)
      {
        // The row of node i in the matrix's local numbering.
        const std::size_t    row = dim * (solid.global_index[i] - first);
        const Tensor<1, dim> x   = solid.position[i] - centre;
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
    if (problem.parameters().solid.multigrid_aggregation ==
        MultigridAggregation::plain)
      list.set("aggregation: damping factor", 0.);
    list.set("ML output", 0);
    list.set("PDE equations", dim);
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", static_cast<int>(n_modes));
    list.set("null space: vectors", null_space.data());
    amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
    amg->initialize(system_matrix(), list);
  }

  template <int dim>
  void
  NewtonAmgSolver<dim>::set_up(SolidSolveResult &result)
  {
    {
      const auto scope = section(problem.timer(), "solid: tangent assembly");
      assemble();
    }
    const auto scope = section(problem.timer(), "solid: AMG set-up");
    build_preconditioner();
    amg_revision = problem.tangent_revision();
    reuse.built();
    ++result.multigrid_setups;
  }

  template <int dim>
  const TrilinosWrappers::SparseMatrix &
  NewtonAmgSolver<dim>::system_matrix() const
  {
    return problem.hanging_vertices() != nullptr ? condensed : matrix;
  }

  template <int dim>
  SolidSolveResult
  NewtonAmgSolver<dim>::solve(std::vector<double> &u,
                              const double         scale,
                              const unsigned int   step,
                              const double         t,
                              const double         reduction)
  {
    const auto         &solid   = problem.peridynamic_solid();
    const std::size_t   n_owned = solid.n_owned_nodes();
    const double        tol     = problem.parameters().solid.residual_tolerance;
    SolidSolveResult    result;
    std::vector<double> r;
    result.residual = problem.residual(u, r);
    while (result.residual > tol * scale)
      {
        // A grown PD zone has wider rows.
        if (pattern_zone_revision != problem.zone_revision())
          {
            const auto scope =
              section(problem.timer(), "solid: tangent pattern");
            amg.reset(); // it refers to the old matrix
            make_pattern();
            // The pattern's rows were many small blocks, now free but kept
            // by malloc; hand them back before ML allocates its hierarchy,
            // which would otherwise come on top (at 160k nodes the peak
            // falls by 60 MB with plain aggregation).
            malloc_trim(0);
          }
        // A hierarchy kept from an older tangent (matrix free: the CG
        // applies the current one) stays while the monitor allows it.
        if (!amg ||
            (problem.tangent_revision() != amg_revision && !reuse.keep(step)))
          set_up(result);
        TrilinosWrappers::MPI::Vector rhs(owned_dofs, solid.communicator()),
          increment(owned_dofs, solid.communicator());
        for (std::size_t i = 0; i < n_owned; ++i)
          for (unsigned int d = 0; d < dim; ++d)
            rhs[dim * solid.global_index[i] + d] = r[dim * i + d];
        rhs.compress(VectorOperation::insert);
        // The linear solve only needs to beat the Newton tolerance, or,
        // inexact, to cut the residual by the reduction asked for.
        const unsigned int max_cg =
          problem.parameters().solid.max_cg_iterations;
        const double target =
          std::max(0.1 * tol * scale, reduction * result.residual);
        const double  initial = rhs.l2_norm();
        bool          reused  = problem.tangent_revision() != amg_revision;
        SolverControl control(
          reused ? std::min(max_cg, reuse.iteration_limit(initial, target)) :
                   max_cg,
          target,
          false,
          false);
        // deal.II's CG rather than AztecOO's: AztecOO recomputes the
        // matrix's infinity norm (a full pass over the wide PD rows, which
        // Epetra does not cache) and sets itself up at every solve. On the
        // short inexact solves of Ex. 5 at the paper's resolution the
        // solid's CG time fell from 28.7 s to 16.0 s (30 steps, 2 ranks).
        // A hybrid solid's spliced tangent is not symmetric: GMRES,
        // preconditioned from the right so that it measures the true
        // residual. False when it does not converge.
        const auto linear_solve = [&](const auto &K) {
          try
            {
              if (solid.has_finite_element_nodes())
                SolverGMRES<TrilinosWrappers::MPI::Vector>(
                  control,
                  typename SolverGMRES<
                    TrilinosWrappers::MPI::Vector>::AdditionalData(100, true))
                  .solve(K, increment, rhs, *amg);
              else
                SolverCG<TrilinosWrappers::MPI::Vector>(control).solve(
                  K, increment, rhs, *amg);
              return true;
            }
          catch (const std::exception &)
            {
              return false;
            }
        };
        const auto converged = [&]() {
          const auto scope = section(problem.timer(), "solid: linear solve");
          return matrix_free ? linear_solve(*tangent) :
                               linear_solve(system_matrix());
        };
        bool done = converged();
        if (!done && reused)
          {
            // The kept hierarchy has become too slow for the tangent (or
            // failed on it): its iterations were spent, the solve starts
            // again from zero on a fresh one, as without reuse.
            result.linear_iterations += control.last_step();
            set_up(result);
            reused    = false;
            increment = 0;
            control   = SolverControl(max_cg, target, false, false);
            done      = converged();
          }
        if (!done)
          {
            if (!std::isfinite(control.last_value()))
              throw NumericalError(
                "solid (Newton), step " + std::to_string(step) +
                ", t = " + std::to_string(t) +
                ": the CG residual is not finite. Either the loads hold a "
                "NaN or an overflow (a diverging coupled solution), or the "
                "tangent is singular or indefinite after bonds broke (a "
                "piece held through a mechanism, which the check for "
                "detached fragments does not detect).");
            throw NumericalError(
              "solid (Newton), step " + std::to_string(step) +
              ", t = " + std::to_string(t) +
              ": CG did not reach |r| <= " + std::to_string(0.1 * tol * scale) +
              " in " + std::to_string(control.last_step()) +
              " iterations ('Solid/Maximum CG iterations'); last |r| = " +
              std::to_string(control.last_value()) + ".");
          }
        if (!reused)
          reuse.record_fresh(control.last_step(),
                             initial,
                             control.last_value());
        result.linear_iterations += control.last_step();
        for (std::size_t i = 0; i < n_owned; ++i)
          for (unsigned int d = 0; d < dim; ++d)
            u[dim * i + d] += increment[dim * solid.global_index[i] + d];
        problem.set_owned(u);
        ++result.iterations;
        result.residual = problem.residual(u, r);
        check_solid_iteration("Newton",
                              result,
                              problem.parameters().solid.max_newton_iterations,
                              "Solid/Maximum Newton iterations",
                              scale,
                              tol,
                              step,
                              t);
        if (reduction > 0)
          break;
      }
    return result;
  }

  template <int dim>
  std::size_t
  NewtonAmgSolver<dim>::memory_consumption() const
  {
    return matrix.memory_consumption() + condensed.memory_consumption() +
           null_space.size() * sizeof(double);
  }

  template class NewtonAmgSolver<2>;
  template class NewtonAmgSolver<3>;
} // namespace hfpd
