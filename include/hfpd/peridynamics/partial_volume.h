// hfpd: the partial-volume quadrature of the bond sums: how much of a
// neighbour's cell lies inside the horizon ball.
#ifndef hfpd_partial_volume_h
#define hfpd_partial_volume_h

#include <deal.II/base/point.h>

#include <array>
#include <map>

namespace hfpd
{
  using namespace dealii;

  /// The fraction beta of the cell of node j (the dx-box centred on it)
  /// that lies inside the ball of radius delta around node i. The bond sums
  /// then weigh V_j by beta instead of counting the whole cell or nothing,
  /// which is what makes the lattice sums at m = 3 close to the continuum
  /// integrals (doc/verification.md, patch tests).
  ///
  /// The nodes form a uniform lattice, so beta depends only on the integer
  /// offset (x_j - x_i)/dx; each offset is computed once, by the midpoint
  /// rule on n^dim sub-cells, and cached. beta is the same for the offset
  /// and its negative, so both copies of a bond carry the same weight and
  /// the bond forces stay equal and opposite. At the domain's boundary the
  /// full cell is used: the clipping is in V_j already.
  template <int dim>
  class PartialVolume
  {
  public:
    PartialVolume(const double       dx,
                  const double       delta,
                  const unsigned int n = 32);

    double
    fraction(const Point<dim> &x_i, const Point<dim> &x_j);

  private:
    double                                  dx, delta;
    unsigned int                            n;
    std::map<std::array<long, dim>, double> cache;
  };
} // namespace hfpd

#endif
