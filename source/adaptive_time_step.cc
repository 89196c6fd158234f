#include <deal.II/base/mpi.h>

#include <hfpd/adaptive_time_step.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hfpd
{
  namespace
  {
    // The owned entries of @p p (ghosted or not), in a vector without ghosts.
    void
    copy_owned(const TrilinosWrappers::MPI::Vector &p,
               TrilinosWrappers::MPI::Vector       &into)
    {
      const IndexSet &owned = p.locally_owned_elements();
      if (into.size() != p.size() || into.locally_owned_elements() != owned)
        into.reinit(owned, p.get_mpi_communicator());
      for (const auto i : owned)
        into[i] = p[i];
      into.compress(VectorOperation::insert);
    }
  } // namespace

  template <int dim>
  AdaptiveTimeStep<dim>::AdaptiveTimeStep(const Parameters &prm)
    : control(prm.step_control)
    , smallest(control.min_step > 0 ? control.min_step :
                                      1e-3 * prm.time.time_step)
    , largest(control.max_step > 0 ? control.max_step :
                                     std::numeric_limits<double>::max())
    , desired(prm.time.time_step)
  {}

  template <int dim>
  void
  AdaptiveTimeStep<dim>::begin_step(const TrilinosWrappers::MPI::Vector &p)
  {
    copy_owned(p, p_start);
  }

  template <int dim>
  typename AdaptiveTimeStep<dim>::Verdict
  AdaptiveTimeStep<dim>::assess(const double                         dt,
                                const bool                           shortened,
                                const TrilinosWrappers::MPI::Vector &p,
                                const types::global_dof_index bonds_broken)
  {
    const MPI_Comm comm    = p.get_mpi_communicator();
    const bool     can_cut = dt > smallest * (1 + 1e-9);
    Verdict        verdict;
    if (control.max_bonds_broken > 0 &&
        bonds_broken > control.max_bonds_broken && can_cut)
      {
        std::ostringstream s;
        s << bonds_broken << " bonds broke, more than 'Time/Maximum bonds "
          << "broken per step' = " << control.max_bonds_broken;
        return {false,
                s.str(),
                std::max(smallest, control.rejection_factor * dt)};
      }

    // The estimate, where the last two steps are smooth.
    double     e     = -1;
    double     p_max = 0, difference = 0;
    const auto owned = p.locally_owned_elements();
    for (const auto i : owned)
      p_max = std::max(p_max, std::abs(p[i]));
    p_scale = std::max(p_scale, Utilities::MPI::max(p_max, comm));
    if (has_history && bonds_broken == 0)
      {
        const double ratio = dt / previous_dt;
        for (const auto i : owned)
          {
            const double predicted =
              p_start[i] + ratio * (p_start[i] - p_previous[i]);
            difference = std::max(difference, std::abs(p[i] - predicted));
          }
        difference = Utilities::MPI::max(difference, comm);
        e =
          p_scale > 0 ? dt / (2 * dt + previous_dt) * difference / p_scale : 0.;
      }
    const double factor =
      e < 0  ? 1. :
      e == 0 ? control.max_growth :
               std::clamp(0.9 * std::sqrt(control.tolerance / e),
                          0.1,
                          control.max_growth);
    if (e > 2 * control.tolerance && can_cut)
      {
        std::ostringstream s;
        s << "its estimated error " << e << " exceeds twice 'Time/Step "
          << "tolerance' = " << control.tolerance;
        return {false,
                s.str(),
                std::max(smallest,
                         dt * std::min(factor, control.rejection_factor))};
      }

    // Accepted: the next step, and the history for its estimate. Within
    // the tolerance the step is kept, bit for bit, until it can grow by the
    // whole 'Maximum step growth': the solvers keep what depends on dt (the
    // monolithic step's factors, the flow matrix and its multigrid). A step
    // shortened to land on a stop says nothing against the longer one.
    double next = dt;
    if (e < 0)
      next = desired;
    else if (e > control.tolerance)
      next = dt * factor;
    else if (shortened)
      next = desired;
    else if (factor >= control.max_growth)
      next = dt * control.max_growth;
    desired     = std::clamp(next, smallest, largest);
    error       = e;
    has_history = bonds_broken == 0;
    previous_dt = dt;
    if (has_history)
      copy_owned(p_start, p_previous);
    return verdict;
  }

  template <int dim>
  typename AdaptiveTimeStep<dim>::Verdict
  AdaptiveTimeStep<dim>::assess_failure(const double       dt,
                                        const std::string &what) const
  {
    if (dt <= smallest * (1 + 1e-9))
      return {};
    return {false,
            "its solve failed (" + what + ")",
            std::max(smallest, control.rejection_factor * dt)};
  }

  template <int dim>
  void
  AdaptiveTimeStep<dim>::serialize(Checkpoint<dim> &checkpoint,
                                   const TrilinosWrappers::MPI::Vector &p)
  {
    checkpoint.value("step control/step", desired);
    checkpoint.value("step control/previous step", previous_dt);
    checkpoint.value("step control/has history", has_history);
    checkpoint.value("step control/pressure scale", p_scale);
    checkpoint.value("step control/error", error);
    checkpoint.value("step control/rejections", n_rejected);
    if (has_history)
      {
        if (!checkpoint.saving())
          copy_owned(p, p_previous);
        checkpoint.node_field("step control/previous pressure", p_previous);
      }
  }

  template class AdaptiveTimeStep<2>;
  template class AdaptiveTimeStep<3>;
} // namespace hfpd
