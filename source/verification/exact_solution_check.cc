#include <hfpd/verification/exact_solution_check.h>

namespace hfpd
{
  template <int dim>
  typename ExactSolutionCheck<dim>::Registry &
  ExactSolutionCheck<dim>::registry()
  {
    static Registry checks("exact solution");
    return checks;
  }

  template class ExactSolutionCheck<2>;
  template class ExactSolutionCheck<3>;
} // namespace hfpd
