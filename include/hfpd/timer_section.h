// hfpd: a TimerOutput section that exists only when a timer is attached.
#ifndef hfpd_timer_section_h
#define hfpd_timer_section_h

#include <deal.II/base/timer.h>

#include <optional>
#include <string>

namespace hfpd
{
  inline std::optional<dealii::TimerOutput::Scope>
  section(dealii::TimerOutput *timer, const std::string &name)
  {
    std::optional<dealii::TimerOutput::Scope> scope;
    if (timer)
      scope.emplace(*timer, name);
    return scope;
  }
} // namespace hfpd

#endif
