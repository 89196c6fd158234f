// hfpd: the subsections that the Darcy flow solver reads: "Time" (the theta
// scheme and its step) and "Linear solver" (the pressure solve).
#ifndef hfpd_flow_flow_parameters_h
#define hfpd_flow_flow_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  using dealii::ParameterHandler;

  /// How the storage term S is integrated.
  enum class StorageMatrix
  {
    consistent,
    lumped
  };

  struct TimeParameters
  {
    double        end_time          = 1;
    double        time_step         = 0.01;
    double        refined_time_step = 0;
    double        refine_after      = 0;
    double        theta             = 1;
    StorageMatrix storage_matrix    = StorageMatrix::consistent;

    void
    add_parameters(ParameterHandler &prm);
  };

  /// The solver of the pressure system.
  enum class LinearSolverType
  {
    cg_amg,
    cg_amg_low_memory,
    direct
  };

  /// The .prm name of @p type, for messages.
  const std::string &
  name_of(LinearSolverType type);

  struct LinearSolverParameters
  {
    LinearSolverType type               = LinearSolverType::cg_amg;
    double           relative_tolerance = 1e-10;
    unsigned int     max_iterations     = 1000;

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
