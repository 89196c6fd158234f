#include <hfpd/verification/mandel_solution.h>

#include <cmath>

namespace hfpd
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    // sum_n term(alpha_n) exp(-alpha_n^2 c t/a^2), until the factor is
    // below round-off.
    template <typename Term>
    double
    series(const std::vector<double> &roots,
           const double               rate, // c/a^2
           const double               t,
           const Term                &term)
    {
      double sum = 0;
      for (const double r : roots)
        {
          const double decay = std::exp(-r * r * rate * t);
          if (decay < 1e-18)
            break;
          sum += term(r, std::sin(r), std::cos(r)) * decay;
        }
      return sum;
    }
  } // namespace

  MandelSolution::MandelSolution(const double E,
                                 const double nu,
                                 const double alpha,
                                 const double storage,
                                 const double mobility,
                                 const double a,
                                 const double force)
    : nu(nu)
    , G(E / (2 * (1 + nu)))
    , mobility(mobility)
    , a(a)
    , F(force)
  {
    const double K   = E / (3 * (1 - 2 * nu));
    const double M   = 1 / storage;
    const double K_u = K + alpha * alpha * M;
    B                = alpha * M / K_u;
    nu_u             = (3 * K_u - 2 * G) / (2 * (3 * K_u + G));
    c                = mobility * M * (K + 4 * G / 3) / (K_u + 4 * G / 3);
    p0               = F * B * (1 + nu_u) / (3 * a);
    // tan(x) = A x has one root in (n pi, n pi + pi/2) for each n >= 0
    // (A > 1): g = sin x - A x cos x changes sign there.
    const double A = (1 - nu) / (nu_u - nu);
    const auto   g = [A](const double x) {
      return std::sin(x) - A * x * std::cos(x);
    };
    for (unsigned int n = 0; n < 2000; ++n)
      {
        double       lo = n * pi + (n == 0 ? 1e-9 : 0.), hi = n * pi + pi / 2;
        const double g_lo = g(lo);
        for (unsigned int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k)
          {
            const double mid                       = 0.5 * (lo + hi);
            ((g(mid) < 0) == (g_lo < 0) ? lo : hi) = mid;
          }
        roots.push_back(0.5 * (lo + hi));
      }
  }

  double
  MandelSolution::pressure(const double x, const double t) const
  {
    if (t <= 0)
      return x < a ? p0 : 0.;
    return 2 * p0 *
           series(roots,
                  c / (a * a),
                  t,
                  [&](const double r, const double s, const double co) {
                    return s / (r - s * co) * (std::cos(r * x / a) - co);
                  });
  }

  double
  MandelSolution::vertical_strain(const double t) const
  {
    if (t <= 0)
      return -F * (1 - nu_u) / (2 * G * a);
    const double sum =
      series(roots,
             c / (a * a),
             t,
             [](const double r, const double s, const double co) {
               return s * co / (r - s * co);
             });
    return -F * (1 - nu) / (2 * G * a) + F * (1 - nu_u) / (G * a) * sum;
  }

  double
  MandelSolution::consolidation_coefficient_from_skempton() const
  {
    return 2 * mobility * B * B * G * (1 - nu) * (1 + nu_u) * (1 + nu_u) /
           (9 * (1 - nu_u) * (nu_u - nu));
  }
} // namespace hfpd
