// hfpd: the exact solution of paper Ex. 2, pressure diffusion along a crack.
#ifndef hfpd_single_crack_diffusion_h
#define hfpd_single_crack_diffusion_h

namespace hfpd
{
  /// A crack of length L, pressure P0 suddenly at x = 0, closed at x = L:
  /// 1D diffusion with diffusivity D, T_d = D t/L^2 (paper Eqs. 4.3-4.4 with
  /// erratum E11: T and T_d are the same quantity).
  struct SingleCrackDiffusion
  {
    /// P/P0 at distance x from the pressurised end, x/L in [0, 1].
    static double
    pressure_ratio(const double x_over_L, const double T_d);
  };
} // namespace hfpd

#endif
