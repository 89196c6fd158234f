// hfpd: how a crack's aperture becomes the permeability of a fracture
// element. A small swappable class, chosen by name in the .prm file.
#ifndef hfpd_permeability_law_h
#define hfpd_permeability_law_h

#include <memory>
#include <string>

namespace hfpd
{
  class PermeabilityLaw
  {
  public:
    virtual ~PermeabilityLaw() = default;

    /// Fracture permeability k_f [m^2] of an element of width h [m] crossed
    /// by a crack of aperture a [m].
    virtual double
    permeability(const double aperture, const double element_width) const = 0;

    /// The share of the element's volume that is crack fluid, which sets the
    /// fracture storage: s_f = f/K_w + (1 - f) s_r.
    virtual double
    fluid_fraction(const double aperture, const double element_width) const = 0;

    /// The laws by their .prm names: 'cubic law' and
    /// 'cubic law per element width'.
    static std::unique_ptr<PermeabilityLaw>
    create(const std::string &name);
  };
} // namespace hfpd

#endif
