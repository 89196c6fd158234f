// hfpd: the two ways a run stops early, each with a message for the user.
#ifndef hfpd_errors_h
#define hfpd_errors_h

#include <stdexcept>

namespace hfpd
{
  /// A bad .prm file or an inconsistent scene: the message names the entry,
  /// the value and what is allowed. Raised before any output is written.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// Numerical trouble (a NaN, a solver that does not converge): the message
  /// says what failed, at which step and time, and where.
  class NumericalError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace hfpd

#endif
