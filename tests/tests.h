// hfpd tests: the small part of deal.II's tests.h that hfpd's tests need.
#ifndef hfpd_tests_h
#define hfpd_tests_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <hfpd/parameters.h>

#include <fstream>
#include <iomanip>
#include <list>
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

/// Parameters from .prm text on top of the defaults. Parameters cannot be
/// copied (a handler binds its members), so they are kept here until the
/// test ends.
inline const hfpd::Parameters &
parameters_from(const std::string &text)
{
  static std::list<hfpd::Parameters> parsed;
  dealii::ParameterHandler           prm;
  hfpd::Parameters                  &p = parsed.emplace_back();
  p.read_from_string(prm, text);
  return p;
}

#endif
