#include <hfpd/coupling/permeability_law.h>

namespace hfpd
{
  PermeabilityLaw::Registry &
  PermeabilityLaw::registry()
  {
    static Registry laws;
    return laws;
  }

  std::unique_ptr<PermeabilityLaw>
  PermeabilityLaw::create(const std::string &name)
  {
    return registry().create(name, "permeability law");
  }
} // namespace hfpd
