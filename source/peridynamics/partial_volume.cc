#include <hfpd/errors.h>
#include <hfpd/peridynamics/partial_volume.h>

#include <cmath>

namespace hfpd
{
  template <int dim>
  PartialVolume<dim>::PartialVolume(const double       dx,
                                    const double       delta,
                                    const unsigned int n)
    : dx(dx)
    , delta(delta)
    , n(n)
  {}

  template <int dim>
  double
  PartialVolume<dim>::fraction(const Point<dim> &x_i, const Point<dim> &x_j)
  {
    std::array<long, dim> offset;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const double k = (x_j[d] - x_i[d]) / dx;
        offset[d]      = std::lround(k);
        if (std::abs(k - offset[d]) > 1e-6)
          throw NumericalError("partial volumes need the nodes on a uniform "
                               "lattice of spacing dx");
        // The cell and the ball are symmetric in each axis.
        offset[d] = std::abs(offset[d]);
      }
    const auto found = cache.find(offset);
    if (found != cache.end())
      return found->second;

    // Nearest and farthest points of the cell: all out, or all in.
    double near2 = 0, far2 = 0;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const double c = offset[d] * dx;
        near2 += std::pow(std::max(0., c - 0.5 * dx), 2);
        far2 += std::pow(c + 0.5 * dx, 2);
      }
    double beta;
    if (near2 >= delta * delta)
      beta = 0;
    else if (far2 <= delta * delta)
      beta = 1;
    else
      {
        // Midpoint rule on n^dim sub-cells.
        const double                  h      = dx / n;
        unsigned long                 inside = 0, total = 1;
        std::array<unsigned int, dim> k{};
        for (unsigned int d = 0; d < dim; ++d)
          total *= n;
        for (unsigned long s = 0; s < total; ++s)
          {
            unsigned long rest = s;
            double        r2   = 0;
            for (unsigned int d = 0; d < dim; ++d)
              {
                k[d] = rest % n;
                rest /= n;
                const double y = offset[d] * dx - 0.5 * dx + (k[d] + 0.5) * h;
                r2 += y * y;
              }
            inside += (r2 <= delta * delta);
          }
        beta = double(inside) / total;
      }
    cache.emplace(offset, beta);
    return beta;
  }

  template class PartialVolume<2>;
  template class PartialVolume<3>;
} // namespace hfpd
