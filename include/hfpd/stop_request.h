// hfpd: a stop asked for by SIGINT or SIGTERM (Ctrl-C, a batch system's
// time limit, mpirun passing either on). The handler only records the
// signal; the time loop asks after each step, all ranks together, and
// ends the run there: the step is finished, its rows written and the
// summary printed, and hfpd exits with code 5.
#ifndef hfpd_stop_request_h
#define hfpd_stop_request_h

#include <mpi.h>

namespace hfpd
{
  class StopRequest
  {
  public:
    /// Installs the handler for SIGINT and SIGTERM.
    static void
    install();

    /// The signal received by any rank of @p comm (0 if none). Collective:
    /// every rank must call it at the same point.
    static int
    received(const MPI_Comm comm);

    /// The exit code of a run stopped this way.
    static constexpr int exit_code = 5;
  };
} // namespace hfpd

#endif
