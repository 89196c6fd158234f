#include <hfpd/time_grid.h>

#include <algorithm>
#include <cmath>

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

  double
  TimeGrid::tolerance() const
  {
    return 1e-9 * std::max(time_step, std::abs(time));
  }

  double
  TimeGrid::next_step_size() const
  {
    const double tiny = tolerance();
    const double base = (refined_time_step > 0 && time >= refine_after - tiny) ?
                          refined_time_step :
                          time_step;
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
