#include <hfpd/errors.h>
#include <hfpd/time_grid.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hfpd
{
  TimeGrid::TimeGrid(const Parameters          &prm,
                     const std::vector<double> &check_times)
    : end_time(prm.time.end_time)
    , time_step(prm.time.time_step)
    , refined_time_step(prm.time.refined_time_step)
    , refine_after(prm.time.refine_after)
    , sample_times(prm.output.sample_times)
  {
    stops = {end_time};
    stops.insert(stops.end(), sample_times.begin(), sample_times.end());
    stops.insert(stops.end(), check_times.begin(), check_times.end());
    if (refined_time_step > 0 && refine_after > 0 && refine_after < end_time)
      stops.push_back(refine_after);
    std::sort(stops.begin(), stops.end());
  }

  void
  TimeGrid::check(const Parameters &prm)
  {
    const auto &t       = prm.time;
    const auto &control = prm.step_control;
    if (control.control == StepControl::adaptive)
      {
        std::ostringstream s;
        if (t.refined_time_step > 0)
          s << "'Time/Step control = adaptive' chooses the steps itself; it "
               "takes no 'Time/Refined time step' (given "
            << t.refined_time_step << "): set it to 0.";
        else if (control.min_step > t.time_step)
          s << "'Time/Minimum time step' = " << control.min_step
            << " exceeds 'Time/Time step' = " << t.time_step
            << ", the first step of 'Step control = adaptive'.";
        else if (control.max_step > 0 &&
                 control.max_step < std::max(control.min_step, t.time_step))
          s << "'Time/Maximum time step' = " << control.max_step
            << " is below 'Time/Time step' = " << t.time_step
            << " or 'Time/Minimum time step' = " << control.min_step
            << " (0: no limit).";
        if (!s.str().empty())
          throw InputError(s.str());
        // Its steps are its own; the count below is of fixed steps.
        return;
      }
    const bool refined = t.refined_time_step > 0 && t.refine_after > 0 &&
                         t.refine_after < t.end_time;
    const double before = refined ? t.refine_after : t.end_time;
    const double steps =
      before / t.time_step +
      (refined ? (t.end_time - t.refine_after) / t.refined_time_step : 0.);
    if (steps <= max_steps)
      return;
    std::ostringstream s;
    s << "entries 'Time/End time' = " << t.end_time
      << " and 'Time/Time step' = " << t.time_step;
    if (refined)
      s << ", 'Refine after' = " << t.refine_after
        << " and 'Refined time step' = " << t.refined_time_step;
    s << " need " << steps << " steps; at most " << max_steps
      << " are allowed (a step this small also stops advancing the time, "
         "which is held to 1e-9 of itself). Give a larger step or an "
         "earlier end.";
    throw InputError(s.str());
  }

  double
  TimeGrid::tolerance() const
  {
    return 1e-9 * std::max(time_step, std::abs(time));
  }

  double
  TimeGrid::next_step_size() const
  {
    const bool refined =
      refined_time_step > 0 && time >= refine_after - tolerance();
    return next_step_size(refined ? refined_time_step : time_step);
  }

  double
  TimeGrid::next_step_size(const double base) const
  {
    const double tiny = tolerance();
    const auto   next =
      std::find_if(stops.begin(), stops.end(), [&](const double s) {
        return s > time + tiny;
      });
    const double next_stop = next == stops.end() ? end_time : *next;
    double       dt        = std::min(base, next_stop - time);
    if (next_stop - (time + dt) < 1e-3 * base)
      dt = next_stop - time;
    return dt;
  }

  void
  TimeGrid::advance(const double dt)
  {
    time =
      (std::abs(time + dt - end_time) <= tolerance()) ? end_time : time + dt;
    ++step;
  }

  bool
  TimeGrid::is_at(const double t) const
  {
    return std::abs(t - time) <= tolerance();
  }

  bool
  TimeGrid::is_at_any(const std::vector<double> &times) const
  {
    return std::any_of(times.begin(), times.end(), [&](const double t) {
      return is_at(t);
    });
  }
} // namespace hfpd
