// hfpd: the "Pressure driven" subsection of the 'pressure driven' scene kind
// (paper Sect. 4.3).
#ifndef hfpd_pressure_driven_parameters_h
#define hfpd_pressure_driven_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  using dealii::ParameterHandler;

  struct PressureDrivenParameters
  {
    std::string crack_pressure = "0"; // function of t
    bool        two_way        = false;

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
