// hfpd: one double with the interface of BondLanes, so that the bond loops
// (osb_bond_kernels) compile to plain scalar code, node by node, where the
// target has no AVX2 (the portable build's default).
#ifndef hfpd_scalar_lane_h
#define hfpd_scalar_lane_h

#include <cstddef>
#include <cstdint>

namespace hfpd
{
  class ScalarLane
  {
  public:
    static constexpr unsigned int width = 1;

    ScalarLane() = default;

    static ScalarLane
    broadcast(const double a)
    {
      return ScalarLane(a);
    }

    static ScalarLane
    load(const double *p)
    {
      return ScalarLane(*p);
    }

    void
    store(double *p) const
    {
      *p = v;
    }

    static ScalarLane
    gather(const double *base, const std::int32_t *j)
    {
      return ScalarLane(base[*j]);
    }

    /// out[f] = records[n_fields j + f].
    template <unsigned int n_fields>
    static void
    transpose_records(const double       *records,
                      const std::int32_t *j,
                      ScalarLane (&out)[n_fields])
    {
      const double *record = records + std::size_t(n_fields) * *j;
      for (unsigned int f = 0; f < n_fields; ++f)
        out[f].v = record[f];
    }

    friend ScalarLane
    operator+(const ScalarLane a, const ScalarLane b)
    {
      return ScalarLane(a.v + b.v);
    }

    friend ScalarLane
    operator-(const ScalarLane a, const ScalarLane b)
    {
      return ScalarLane(a.v - b.v);
    }

    friend ScalarLane
    operator*(const ScalarLane a, const ScalarLane b)
    {
      return ScalarLane(a.v * b.v);
    }

  private:
    explicit ScalarLane(const double a)
      : v(a)
    {}

    double v;
  };
} // namespace hfpd

#endif
