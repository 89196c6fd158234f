#include <hfpd/coupling/permeability_law.h>

namespace hfpd
{
  std::unique_ptr<PermeabilityLaw>
  PermeabilityLaw::create(const std::string &name)
  {
    return Registry::instance().create(name, "permeability law");
  }
} // namespace hfpd
