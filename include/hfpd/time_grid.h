// hfpd: the times a run steps through. One class owns the step sizes (the
// 'Time step', the 'Refined time step' after 'Refine after'), the landing
// on every stop (the end, the sample times, the exact-solution checks'
// times) and the one tolerance by which two times are the same; deal.II's
// DiscreteTime is the model.
#ifndef hfpd_time_grid_h
#define hfpd_time_grid_h

#include <hfpd/parameters.h>

#include <vector>

namespace hfpd
{
  class TimeGrid
  {
  public:
    /// Steps from 0 to 'Time/End time', landing exactly on 'Output/Sample
    /// times', on @p check_times and on 'Time/Refine after'.
    TimeGrid(const Parameters &prm, const std::vector<double> &check_times);

    /// At most this many steps: a step so small that the run would never
    /// end (or never advance t) is refused before anything is written.
    static constexpr double max_steps = 1e7;

    /// Throws InputError, naming the entries, if the steps of @p prm need
    /// more than max_steps steps to reach 'Time/End time'.
    static void
    check(const Parameters &prm);

    double
    current() const
    {
      return time;
    }

    /// The number of steps taken.
    unsigned int
    step_number() const
    {
      return step;
    }

    double
    end() const
    {
      return end_time;
    }

    bool
    is_at_end() const
    {
      return time >= end_time - tolerance();
    }

    /// The next step: the base step (refined after 'Refine after'),
    /// shortened to land on the next stop, and lengthened to the stop where
    /// it would leave a sliver of less than 1e-3 of the base step before it.
    double
    next_step_size() const;

    /// The same for a base step of @p base ('Time/Step control =
    /// adaptive': AdaptiveTimeStep's).
    double
    next_step_size(const double base) const;

    /// Moves to current() + @p dt (exactly onto the end time if within the
    /// tolerance of it).
    void
    advance(const double dt);

    /// Whether @p t is the current time, within the tolerance.
    bool
    is_at(const double t) const;

    /// Whether the current time is one of @p times.
    bool
    is_at_any(const std::vector<double> &times) const;

    /// Whether the current time is one of 'Output/Sample times'.
    bool
    is_sample_time() const
    {
      return is_at_any(sample_times);
    }

    /// Write or read the time and the step number (a Checkpoint).
    template <class Checkpoint>
    void
    serialize(Checkpoint &checkpoint)
    {
      checkpoint.value("time/time", time);
      checkpoint.value("time/step", step);
    }

  private:
    /// Two times closer than this are the same: 1e-9 of the base step, or
    /// of the time itself once rounding in t exceeds that.
    double
    tolerance() const;

    const double        end_time, time_step, refined_time_step, refine_after;
    std::vector<double> sample_times;
    std::vector<double> stops; // sorted
    double              time = 0;
    unsigned int        step = 0;
  };
} // namespace hfpd

#endif
