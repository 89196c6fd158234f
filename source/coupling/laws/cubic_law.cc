// hfpd: the paper's cubic law, k_f = a^2/12 (Eq. 2.2.8).
#include <hfpd/coupling/permeability_law.h>

namespace hfpd
{
  namespace
  {
    /// Parallel-plate flow in a crack of aperture a: k_f = a^2/12. Applied
    /// to a whole element row, the element carries the transmissivity
    /// h a^2/12 of a crack as wide as the element, which is what paper Ex. 2
    /// assumes.
    class CubicLaw : public PermeabilityLaw
    {
    public:
      double
      permeability(const double aperture, const double) const override
      {
        return aperture * aperture / 12.;
      }

      /// The element is the crack: all fluid, s_f = 1/K_w (paper Sect. 2.2).
      double
      fluid_fraction(const double, const double) const override
      {
        return 1.;
      }
    };
  } // namespace

  HFPD_REGISTER_PERMEABILITY_LAW(CubicLaw,
                                 0,
                                 "cubic law",
                                 "k_f = a^2/12 over the whole element (Eq. "
                                 "2.2.8).")
} // namespace hfpd
