// hfpd: a straight crack segment in the x-y plane.
#ifndef hfpd_line_segment_h
#define hfpd_line_segment_h

#include <deal.II/base/point.h>

#include <cmath>

namespace hfpd
{
  using dealii::Point;

  /// A crack segment from a to b. In 3D it is extruded through the whole
  /// z range, so only the x-y projection of a bond matters.
  struct LineSegment
  {
    Point<2> a;
    Point<2> b;

    double
    length() const
    {
      return a.distance(b);
    }

    /// Side of the infinite line through a and b on which x lies: +1 on the
    /// left (counter-clockwise) side or on the line, -1 on the right. Points
    /// on the line count as left so that a bond touching the line is cut
    /// exactly once (a half-open rule; no bond is cut twice or missed).
    int
    side(const Point<2> &x) const
    {
      const double cross =
        (b[0] - a[0]) * (x[1] - a[1]) - (b[1] - a[1]) * (x[0] - a[0]);
      const double scale =
        length() * (std::abs(x[0] - a[0]) + std::abs(x[1] - a[1]) + length());
      return (cross >= -1e-12 * scale) ? +1 : -1;
    }

    /// Whether the bond from p to q crosses this segment (the segment's end
    /// points count as part of it).
    bool
    cuts(const Point<2> &p, const Point<2> &q) const
    {
      if (side(p) == side(q))
        return false;
      const auto orient =
        [](const Point<2> &o, const Point<2> &u, const Point<2> &v) {
          return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0]);
        };
      const double oa    = orient(p, q, a);
      const double ob    = orient(p, q, b);
      const double scale = 1e-12 * p.distance(q) * (length() + p.distance(q));
      return (oa <= scale && ob >= -scale) || (oa >= -scale && ob <= scale);
    }
  };
} // namespace hfpd

#endif
