// hfpd: a hole in the body ('Geometry/Holes'): a disc in 2D, a ball or a
// cylinder through the box in 3D, filled with fluid (a wellbore, a cavity).
//
// The mesh keeps its cells inside the hole. The hole holds no material:
// every bond with a point inside it starts broken, like a bond across a
// crack, so the nodes inside carry no stiffness (they are frozen as
// detached nodes) and the fluid in the hole pushes on its wall through
// those broken bonds with its full pressure, as the fluid in a crack pushes
// on the crack's faces. The staircase wall that results is the one a PD
// lattice has anyway.
#ifndef hfpd_hole_h
#define hfpd_hole_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace hfpd
{
  using dealii::Point;
  using dealii::Tensor;

  template <int dim>
  struct Hole
  {
    Point<dim> centre;
    double     radius = 0;
    /// The cylinder's axis (a unit vector, 3D only); zero for a disc or
    /// ball.
    Tensor<1, dim> axis;

    bool
    is_cylinder() const
    {
      return axis.norm() > 0;
    }

    /// The offset of @p p from the centre (disc, ball) or from the axis
    /// (cylinder): an affine map, so a bond's image is a segment.
    Tensor<1, dim>
    radial(const Point<dim> &p) const
    {
      Tensor<1, dim> r = p - centre;
      if (is_cylinder())
        r -= (r * axis) * axis;
      return r;
    }

    double
    distance(const Point<dim> &p) const
    {
      return radial(p).norm();
    }

    /// Whether @p p lies strictly inside (a node on the wall is material).
    bool
    contains(const Point<dim> &p) const
    {
      return distance(p) < radius * (1 - 1e-10);
    }

    /// Whether the bond p-q passes through the hole's interior: its closest
    /// point to the centre (or axis) lies inside. A chord between two wall
    /// nodes is cut; a bond that only touches the wall is not.
    bool
    cuts(const Point<dim> &p, const Point<dim> &q) const
    {
      const Tensor<1, dim> a = radial(p), d = radial(q) - a;
      const double         dd = d.norm_square();
      const double         s  = dd > 0 ? std::clamp(-(a * d) / dd, 0., 1.) : 0.;
      return (a + s * d).norm() < radius * (1 - 1e-10);
    }

    /// The share of the axis-aligned box [@p low, @p high] (a cell) inside
    /// the hole, sampled at 8^dim points; 0 or 1 without sampling where
    /// the box lies wholly outside or inside.
    double
    volume_fraction(const Point<dim> &low, const Point<dim> &high) const
    {
      const Point<dim> mid       = 0.5 * (low + high);
      const double     half_diag = 0.5 * low.distance(high);
      const double     r         = distance(mid);
      if (r >= radius + half_diag)
        return 0.;
      if (r + half_diag <= radius)
        return 1.;
      constexpr unsigned int n      = 8;
      unsigned int           inside = 0, total = 1;
      for (unsigned int d = 0; d < dim; ++d)
        total *= n;
      for (unsigned int k = 0; k < total; ++k)
        {
          Point<dim>   x;
          unsigned int rest = k;
          for (unsigned int d = 0; d < dim; ++d, rest /= n)
            x[d] = low[d] + (rest % n + 0.5) / n * (high[d] - low[d]);
          inside += contains(x);
        }
      return double(inside) / total;
    }

    /// The hole's bounding box within the domain [@p low, @p high] (a
    /// cylinder runs through it along its axis).
    std::pair<Point<dim>, Point<dim>>
    bounding_box(const Point<dim> &low, const Point<dim> &high) const
    {
      Point<dim> a, b;
      for (unsigned int d = 0; d < dim; ++d)
        {
          // A cylinder reaches along its axis; across it, its radius
          // times the axis' sine to that coordinate.
          const double along = is_cylinder() ? std::abs(axis[d]) : 0;
          const double across =
            radius * std::sqrt(std::max(0., 1 - along * along));
          a[d] = along > 1e-12 ? low[d] : std::max(low[d], centre[d] - across);
          b[d] =
            along > 1e-12 ? high[d] : std::min(high[d], centre[d] + across);
        }
      return {a, b};
    }

    /// The wall's area within the domain [@p low, @p high]: 2 pi r (per
    /// unit thickness in 2D), 4 pi r^2, or 2 pi r times the length of the
    /// cylinder's axis inside the box.
    double
    wall_area(const Point<dim> &low, const Point<dim> &high) const;

    /// 'disc at (x, y), radius r' and the like, for messages.
    std::string
    describe() const;
  };

  /// Parse 'Geometry/Holes' (@p text): holes separated by ';', each 'x, y,
  /// r' in 2D, 'x, y, z, r' (a ball) or 'x, y, z, r : ax, ay, az' (a
  /// cylinder along that axis) in 3D; each inside the box [@p low, @p high]
  /// and at least @p dx in radius. Throws InputError naming the hole.
  template <int dim>
  std::vector<Hole<dim>>
  parse_holes(const std::string &text,
              const Point<dim>  &low,
              const Point<dim>  &high,
              const double       dx);

} // namespace hfpd

#endif
