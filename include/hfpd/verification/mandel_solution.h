// hfpd: the exact solution of Mandel's problem (Mandel 1953; in the form of
// Abousleiman, Cheng, Cui, Detournay and Roegiers 1996, Geotechnique 46):
// a poroelastic strip -a < x < a, -b < y < b in plane strain, squeezed at
// t = 0 between two frictionless, impermeable rigid plates by a force 2F
// each (per unit thickness), its sides x = +-a free and drained. At t = 0+
// the pressure is uniform, p_0 = F B (1 + nu_u)/(3a); then it drains from
// the sides, and at the centre it first rises above p_0 (the Mandel-Cryer
// effect). With tan(alpha_n) = alpha_n (1 - nu)/(nu_u - nu),
//
//   p(x, t) = 2 p_0 sum_n sin(alpha_n)/(alpha_n - sin(alpha_n) cos(alpha_n))
//             (cos(alpha_n x/a) - cos(alpha_n)) exp(-alpha_n^2 c t/a^2),
//   eps_yy(t) = -F (1 - nu)/(2 G a) + F (1 - nu_u)/(G a) sum_n sin(alpha_n)
//             cos(alpha_n)/(alpha_n - sin(alpha_n) cos(alpha_n)) exp(...),
//
// the plates' approach u_y(b) = eps_yy b. The constants from the drained
// E, nu (3D moduli: the strain in z is zero, the stress is not), alpha and
// the storage S = 1/M: K_u = K + alpha^2 M, B = alpha M/K_u, nu_u = (3 K_u
// - 2 G)/(2 (3 K_u + G)), c = (k/mu) M (K + 4G/3)/(K_u + 4G/3).
#ifndef hfpd_mandel_solution_h
#define hfpd_mandel_solution_h

#include <vector>

namespace hfpd
{
  class MandelSolution
  {
  public:
    /// @p mobility = k/mu_w, @p a the strip's half width, @p force F on
    /// each plate over the half width a (the plate of a quarter model).
    MandelSolution(double E,
                   double nu,
                   double alpha,
                   double storage,
                   double mobility,
                   double a,
                   double force);

    /// p(x, t), 0 <= x <= a; t = 0 is the undrained state (p_0, 0 at a).
    double
    pressure(double x, double t) const;
    /// eps_yy(t): the plates' approach per unit half height (negative).
    double
    vertical_strain(double t) const;

    double
    initial_pressure() const
    {
      return p0;
    }
    double
    consolidation_coefficient() const
    {
      return c;
    }
    double
    skempton_coefficient() const
    {
      return B;
    }
    double
    undrained_poissons_ratio() const
    {
      return nu_u;
    }
    /// The same c from B and nu_u, 2 (k/mu) B^2 G (1 - nu)(1 + nu_u)^2 /
    /// (9 (1 - nu_u)(nu_u - nu)), as the reference writes it.
    double
    consolidation_coefficient_from_skempton() const;

  private:
    double              nu, G, mobility, a, F;
    double              B = 0, nu_u = 0, c = 0, p0 = 0;
    std::vector<double> roots; // alpha_n, n = 1, 2, ...
  };
} // namespace hfpd

#endif
