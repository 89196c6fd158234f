// hfpd: the cubic law smeared over an element: k_f = a^3/(12 h).
#include <hfpd/coupling/permeability_law.h>

#include <algorithm>

namespace hfpd
{
  namespace
  {
    /// A crack of aperture a smeared over an element of width h: k_f h
    /// equals the crack's transmissivity a^3/12, independent of the mesh.
    class SmearedCubicLaw : public PermeabilityLaw
    {
    public:
      double
      permeability(const double aperture,
                   const double element_width) const override
      {
        return aperture * aperture * aperture / (12. * element_width);
      }

      /// A crack of aperture a fills a/h of the element.
      double
      fluid_fraction(const double aperture,
                     const double element_width) const override
      {
        return std::min(1., aperture / element_width);
      }
    };
  } // namespace

  HFPD_REGISTER_PERMEABILITY_LAW(SmearedCubicLaw,
                                 1,
                                 "cubic law per element width",
                                 "k_f = a^3/(12 h): the crack's transmissivity "
                                 "a^3/12 smeared over the element width h.")
} // namespace hfpd
