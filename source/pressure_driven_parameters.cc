#include <hfpd/pressure_driven_parameters.h>

namespace hfpd
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;

  void
  PressureDrivenParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Pressure driven");
    prm.add_parameter("Crack pressure",
                      crack_pressure,
                      "Pore pressure prescribed on the nodes of the "
                      "fracture-zone elements, a function of t [Pa] "
                      "(paper Sect. 4.3: 60.5e6*t/2200).",
                      Anything());
    prm.add_parameter("Two-way coupling",
                      two_way,
                      "false: the paper's Sect. 4.3, the flow does not see "
                      "the skeleton. true: the flow also sees the "
                      "skeleton's volume change, Q^T du, coupled as 'Fluid "
                      "driven/Coupling scheme' says (doc/verification.md, "
                      "Ex. 3 two-way).",
                      Bool());
    prm.leave_subsection();
  }
} // namespace hfpd
