// hfpd: how a crack's aperture becomes the permeability of a fracture
// element. A small swappable class, chosen by name in the .prm file
// ('Fracture flow/Permeability law'); each law is one file under
// source/coupling/laws/ that registers itself with
// HFPD_REGISTER_PERMEABILITY_LAW.
#ifndef hfpd_permeability_law_h
#define hfpd_permeability_law_h

#include <hfpd/plugin_registry.h>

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

    using Registry = PluginRegistry<PermeabilityLaw>;

    /// The laws by name ('Fracture flow/Permeability law').
    static Registry &
    registry();

    /// The law registered under @p name; InputError listing the registered
    /// names if there is none.
    static std::unique_ptr<PermeabilityLaw>
    create(const std::string &name);
  };
} // namespace hfpd

/// Registers the law @p Class (default-constructible) under @p name at
/// @p position in the list of laws (inside namespace hfpd, after the class).
#define HFPD_REGISTER_PERMEABILITY_LAW(Class, position, name, description) \
  namespace                                                                \
  {                                                                        \
    const bool Class##_registered = hfpd::PermeabilityLaw::registry().add( \
      {position, name, description, nullptr, []() {                        \
         return std::unique_ptr<hfpd::PermeabilityLaw>(                    \
           std::make_unique<Class>());                                     \
       }});                                                                \
  }

#endif
