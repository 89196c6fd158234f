#include <deal.II/base/parallel.h>

#include <hfpd/errors.h>
#include <hfpd/peridynamics/adr_solver.h>

#include <cmath>

namespace hfpd
{
  template <int dim>
  AdrSolver<dim>::AdrSolver(QuasiStaticSolver<dim> &problem)
    : problem(problem)
  {}

  // Absolute row sums of the tangent, row by row (the matrix is never
  // stored).
  template <int dim>
  void
  AdrSolver<dim>::compute_density()
  {
    const auto       &solid   = problem.peridynamic_solid();
    const std::size_t n_owned = solid.n_owned_nodes();
    density.assign(dim * n_owned, 0.);
    parallel::apply_to_subranges(
      0,
      n_owned,
      [&](const std::size_t begin, const std::size_t end) {
        std::vector<std::int32_t> columns, slot(solid.n_local_nodes(), -1);
        std::vector<double>       blocks;
        for (std::size_t i = begin; i < end; ++i)
          {
            problem.force_state().tangent_row(i, columns, blocks, slot);
            for (unsigned int r = 0; r < dim; ++r)
              {
                double sum = 0;
                for (std::size_t s = 0; s < columns.size(); ++s)
                  for (unsigned int e = 0; e < dim; ++e)
                    sum += std::abs(blocks[dim * dim * s + r * dim + e]);
                density[dim * i + r] = 0.25 * sum;
              }
          }
      },
      500);
  }

  template <int dim>
  SolidSolveResult
  AdrSolver<dim>::solve(std::vector<double> &u,
                        const double         scale,
                        const unsigned int   step,
                        const double         t)
  {
    const auto       &solid  = problem.peridynamic_solid();
    const auto       &frozen = problem.frozen();
    const std::size_t n      = dim * solid.n_owned_nodes();
    const double      tol    = problem.parameters().solid.residual_tolerance;
    const MPI_Comm    comm   = solid.communicator();
    if (problem.tangent_revision() != density_revision || density.empty())
      {
        compute_density();
        density_revision = problem.tangent_revision();
      }

    SolidSolveResult    result;
    std::vector<double> r, r_old, v(n, 0.);
    result.residual = problem.residual(u, r);
    while (result.residual > tol * scale)
      {
        double c = 0;
        if (result.iterations > 0)
          {
            // Rayleigh quotient of the local diagonal stiffness.
            double num = 0, den = 0;
            for (std::size_t k = 0; k < n; ++k)
              if (!frozen[k] && v[k] != 0)
                {
                  const double K_kk = -(r[k] - r_old[k]) / (density[k] * v[k]);
                  num += u[k] * K_kk * u[k];
                  den += u[k] * u[k];
                }
            num = Utilities::MPI::sum(num, comm);
            den = Utilities::MPI::sum(den, comm);
            if (num > 0 && den > 0)
              c = std::min(2 * std::sqrt(num / den), 1.9);
          }
        for (std::size_t k = 0; k < n; ++k)
          {
            if (frozen[k])
              continue;
            v[k] = (result.iterations == 0) ?
                     r[k] / (2 * density[k]) :
                     ((2 - c) * v[k] + 2 * r[k] / density[k]) / (2 + c);
            u[k] += v[k];
          }
        problem.set_owned(u);
        r_old = r;
        ++result.iterations;
        result.residual = problem.residual(u, r);
        check_solid_iteration("ADR",
                              result,
                              problem.parameters().solid.max_adr_iterations,
                              "Solid/Maximum ADR iterations",
                              scale,
                              tol,
                              step,
                              t);
      }
    return result;
  }

  template class AdrSolver<2>;
  template class AdrSolver<3>;
} // namespace hfpd
