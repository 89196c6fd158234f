// hfpd: adaptive dynamic relaxation (Kilic and Madenci 2010), the paper's
// quasi-static solver.
#ifndef hfpd_adr_solver_h
#define hfpd_adr_solver_h

#include <hfpd/peridynamics/quasi_static_solver.h>

#include <vector>

namespace hfpd
{
  /// Damped explicit pseudo-time stepping to the static state, with the
  /// time step 1, the fictitious diagonal density Lambda_i = 1/4 sum_k
  /// |K_ik| (a Gershgorin bound that keeps the central difference stable)
  /// and the damping c = 2 sqrt(u^T K^n u/u^T u) from the local diagonal
  /// stiffness K^n_ii = -(r^n_i - r^{n-1}_i)/(Lambda_i v^{n-1/2}_i).
  /// Needs no matrix, but O(n^{1/dim}) times more force evaluations
  /// than Newton needs CG steps.
  template <int dim>
  class AdrSolver
  {
  public:
    explicit AdrSolver(QuasiStaticSolver<dim> &problem);

    /// Iterate from @p u until |r| <= tolerance * @p scale.
    SolidSolveResult
    solve(std::vector<double> &u,
          const double         scale,
          const unsigned int   step,
          const double         t);

  private:
    void
    compute_density();

    QuasiStaticSolver<dim> &problem;
    std::vector<double>     density;              // dim per owned node
    unsigned int            density_revision = 0; // tangent it is for
  };
} // namespace hfpd

#endif
