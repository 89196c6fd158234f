// hfpd: whether the solid's multigrid, set up for an older tangent, is still
// good enough to precondition the current one.
#ifndef hfpd_multigrid_reuse_monitor_h
#define hfpd_multigrid_reuse_monitor_h

#include <hfpd/peridynamics/solid_parameters.h>

namespace hfpd
{
  /// The bookkeeping of 'Solid/Multigrid reuse'. A multigrid's quality is
  /// its CG iterations per tenfold reduction of the residual: the counts
  /// themselves depend on what a solve asks for (an inexact coupling solve
  /// cuts |r| by 0.3, a full one by 1e-7), their rate does not. The rate of
  /// a freshly set-up hierarchy, averaged over its solves on the tangent it
  /// was built for, is the reference; a hierarchy kept after bonds broke
  /// may take 'Solid/Multigrid reuse iteration factor' times the
  /// iterations that rate predicts (and one more, for the few-iteration
  /// solves that round their count up), after which NewtonAmgSolver sets
  /// one up for the current tangent and solves again. 'Reuse within a step'
  /// keeps it only over the breaking rounds of the step in which its
  /// tangent changed: on Ex. 5 case 1 a hierarchy kept over the quiet
  /// steps after a breaking step cost 5.8 % more CG iterations over the
  /// run, about as much time as the set-ups it saved (doc/benchmarks.md,
  /// section 3).
  class MultigridReuseMonitor
  {
  public:
    MultigridReuseMonitor(const MultigridReuse policy, const double factor);

    /// A hierarchy has been set up: its rate is not known yet.
    void
    built();

    /// Whether to keep the hierarchy for a tangent it was not built for,
    /// in step @p step: reuse is on, the hierarchy's rate is known, and
    /// ('reuse within a step') the step is the one of the first such
    /// solve, which the call records.
    bool
    keep(const unsigned int step);

    /// The CG iterations a reused hierarchy may take to bring the residual
    /// from @p initial to @p target (at least 1).
    unsigned int
    iteration_limit(const double initial, const double target) const;

    /// A CG solve with the hierarchy on the tangent it was built for took
    /// @p iterations to bring the residual from @p initial to @p last.
    void
    record_fresh(const unsigned int iterations,
                 const double       initial,
                 const double       last);

  private:
    const MultigridReuse policy;
    const double         factor;
    /// The fresh hierarchy's CG iterations and the decades of reduction
    /// they gave, summed over its solves.
    double iterations = 0, decades = 0;
    /// The step of the first solve with a kept hierarchy (invalid: none).
    unsigned int kept_since = static_cast<unsigned int>(-1);
  };
} // namespace hfpd

#endif
