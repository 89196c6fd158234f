#include <hfpd/coupling/cubic_law.h>
#include <hfpd/coupling/permeability_law.h>
#include <hfpd/coupling/smeared_cubic_law.h>
#include <hfpd/errors.h>

namespace hfpd
{
  std::unique_ptr<PermeabilityLaw>
  PermeabilityLaw::create(const std::string &name)
  {
    if (name == "cubic law")
      return std::make_unique<CubicLaw>();
    if (name == "cubic law per element width")
      return std::make_unique<SmearedCubicLaw>();
    throw InputError("unknown permeability law '" + name +
                     "'; allowed: 'cubic law', 'cubic law per element width'.");
  }
} // namespace hfpd
