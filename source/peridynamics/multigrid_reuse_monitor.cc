#include <hfpd/peridynamics/multigrid_reuse_monitor.h>

#include <algorithm>
#include <cmath>

namespace hfpd
{
  MultigridReuseMonitor::MultigridReuseMonitor(const MultigridReuse policy,
                                               const double         factor)
    : policy(policy)
    , factor(factor)
  {}

  void
  MultigridReuseMonitor::built()
  {
    iterations = 0;
    decades    = 0;
    kept_since = static_cast<unsigned int>(-1);
  }

  bool
  MultigridReuseMonitor::keep(const unsigned int step)
  {
    if (policy == MultigridReuse::rebuild_every_time || !(decades > 0))
      return false;
    if (kept_since == static_cast<unsigned int>(-1))
      kept_since = step;
    return policy == MultigridReuse::reuse_while_fast || step == kept_since;
  }

  unsigned int
  MultigridReuseMonitor::iteration_limit(const double initial,
                                         const double target) const
  {
    const double wanted   = std::max(std::log10(initial / target), 0.);
    const double expected = iterations / decades * wanted;
    return static_cast<unsigned int>(
      std::max(std::ceil(factor * expected), std::ceil(expected) + 1));
  }

  void
  MultigridReuseMonitor::record_fresh(const unsigned int n,
                                      const double       initial,
                                      const double       last)
  {
    // A solve that started below its target (no iteration), or whose
    // residual did not fall (round-off), says nothing about the rate.
    if (n == 0 || !(last > 0) || !(initial > last))
      return;
    iterations += n;
    decades += std::log10(initial / last);
  }
} // namespace hfpd
