#include <deal.II/base/mpi.h>

#include <hfpd/stop_request.h>

#include <csignal>

namespace hfpd
{
  namespace
  {
    volatile std::sig_atomic_t signal_received = 0;

    extern "C" void
    record_signal(const int signal)
    {
      signal_received = signal;
    }
  } // namespace

  void
  StopRequest::install()
  {
    std::signal(SIGINT, record_signal);
    std::signal(SIGTERM, record_signal);
  }

  int
  StopRequest::received(const MPI_Comm comm)
  {
    return dealii::Utilities::MPI::max(static_cast<int>(signal_received), comm);
  }
} // namespace hfpd
