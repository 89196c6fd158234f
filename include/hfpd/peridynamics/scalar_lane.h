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

    /// The record of node *j: fields(...)[f] = records[n_fields *j + f],
    /// read when asked for (a copy of the whole record would stay in
    /// memory: GCC vectorises the copy and then cannot keep its fields in
    /// registers).
    template <unsigned int n_fields>
    struct Fields
    {
      ScalarLane
      operator[](const unsigned int f) const
      {
        return ScalarLane(record[f]);
      }
      const double *record;
    };

    template <unsigned int n_fields>
    static Fields<n_fields>
    fields(const double *records, const std::int32_t *j)
    {
      return {records + std::size_t(n_fields) * *j};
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
