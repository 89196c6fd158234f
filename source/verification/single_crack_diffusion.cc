#include <hfpd/verification/single_crack_diffusion.h>

#include <cmath>

namespace hfpd
{
  // Eq. 4.3: P/P0 = 1 + 4/pi sum_n exp(-(2n+1)^2 pi^2 T/4)
  //                  cos((2n+1) pi zeta/2) (-1)^(n+1)/(2n+1), zeta = (L-x)/L.
  // The terms fall like exp(-n^2 pi^2 T); 400 terms reach round-off for
  // T_d >= 1e-4.
  double
  SingleCrackDiffusion::pressure_ratio(const double x_over_L, const double T_d)
  {
    const double zeta = 1. - x_over_L;
    double       sum  = 0;
    for (int n = 0; n < 400; ++n)
      {
        const double k    = 2. * n + 1.;
        const double sign = (n % 2 == 0) ? -1. : 1.;
        sum += std::exp(-k * k * T_d * M_PI * M_PI / 4.) *
               std::cos(k * M_PI * zeta / 2.) * sign / k;
      }
    return 1. + 4. / M_PI * sum;
  }
} // namespace hfpd
