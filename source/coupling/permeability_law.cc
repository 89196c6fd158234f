#include <hfpd/coupling/permeability_law.h>

namespace hfpd
{
  PermeabilityLaw::Registry &
  PermeabilityLaw::registry()
  {
    static Registry laws("permeability law");
    return laws;
  }

  std::unique_ptr<PermeabilityLaw>
  PermeabilityLaw::create(const std::string &name)
  {
    return registry().create(name);
  }
} // namespace hfpd
