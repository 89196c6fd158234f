// hfpd: what one time step of a scene kind did, passed up by value to the
// driver's common recording (as DarcyFlow::StepReport is).
#ifndef hfpd_step_result_h
#define hfpd_step_result_h

#include <deal.II/base/types.h>

#include <hfpd/flow/darcy_flow.h>

#include <string>
#include <utility>
#include <vector>

namespace hfpd
{
  template <int dim>
  struct StepResult
  {
    typename DarcyFlow<dim>::StepReport flow;
    dealii::types::global_dof_index     bonds_broken   = 0;
    bool                                cascade_capped = false;
    /// The kind's own statistics.csv columns, by name, in the order of
    /// SceneKind::statistics_columns() (from SceneKind::step_columns()).
    std::vector<std::pair<std::string, double>> columns;
  };
} // namespace hfpd

#endif
