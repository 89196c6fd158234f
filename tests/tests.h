// hfpd tests: the small part of deal.II's tests.h that hfpd's tests need.
#ifndef hfpd_tests_h
#define hfpd_tests_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <hfpd/parameters.h>

#include <fstream>
#include <iomanip>
#include <string>

/// The file "output" that the test runner compares; written by rank 0 only,
/// so that a test prints the same on one rank and on two.
inline std::ofstream &
initlog()
{
  static std::ofstream out;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    out.open("output");
  out << std::setprecision(6);
  return out;
}

/// Parameters from .prm text on top of the defaults.
inline hfpd::Parameters
parameters_from(const std::string &text)
{
  dealii::ParameterHandler prm;
  hfpd::Parameters         p;
  p.read_from_string(prm, text);
  return p;
}

#endif
