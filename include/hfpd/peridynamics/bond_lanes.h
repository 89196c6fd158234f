// hfpd: eight doubles, one per lane of a SlicedBondLayout chunk, with the
// few operations the vectorised bond loops need, in AVX-512 (one register)
// or AVX2 (two): the instruction set is the compiler's target when the
// file is compiled ('cmake -DHFPD_NATIVE_ARCH=ON' for the building
// machine's; without AVX2 the loops take ScalarLane instead). Each
// operation is the IEEE operation lane by lane, so the results are those of
// a scalar loop as long as the compiler fuses no multiply-add (the kernels
// are compiled with -ffp-contract=off).
#ifndef hfpd_bond_lanes_h
#define hfpd_bond_lanes_h

#if defined(__AVX512F__) || defined(__AVX2__)

#  include <cstddef>
#  include <cstdint>
#  include <immintrin.h>

namespace hfpd
{
  class BondLanes
  {
  public:
    static constexpr unsigned int width = 8;

    static BondLanes
    broadcast(const double a)
    {
      BondLanes out;
#  if defined(__AVX512F__)
      out.v = _mm512_set1_pd(a);
#  else
      out.v[0] = out.v[1] = _mm256_set1_pd(a);
#  endif
      return out;
    }

    /// Eight consecutive doubles.
    static BondLanes
    load(const double *p)
    {
      BondLanes out;
#  if defined(__AVX512F__)
      out.v = _mm512_loadu_pd(p);
#  else
      out.v[0]            = _mm256_loadu_pd(p);
      out.v[1]            = _mm256_loadu_pd(p + 4);
#  endif
      return out;
    }

    void
    store(double *p) const
    {
#  if defined(__AVX512F__)
      _mm512_storeu_pd(p, v);
#  else
      _mm256_storeu_pd(p, v[0]);
      _mm256_storeu_pd(p + 4, v[1]);
#  endif
    }

    /// Lane l gets base[j_l].
    static BondLanes
    gather(const double *base, const std::int32_t *j)
    {
      BondLanes     out;
      const __m256i index =
        _mm256_loadu_si256(reinterpret_cast<const __m256i *>(j));
      // The masked forms, from zero: GCC 12 warns that the unmasked ones
      // read an uninitialised register.
#  if defined(__AVX512F__)
      out.v =
        _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, index, base, 8);
#  else
      const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
      out.v[0]          = _mm256_mask_i32gather_pd(
        _mm256_setzero_pd(), base, _mm256_castsi256_si128(index), all, 8);
      out.v[1] = _mm256_mask_i32gather_pd(
        _mm256_setzero_pd(), base, _mm256_extracti128_si256(index, 1), all, 8);
#  endif
      return out;
    }

    /// The fields of the records of the lanes' nodes @p j, transposed
    /// (fields(...)[f] lane l = records[n_fields j_l + f]).
    template <unsigned int n_fields>
    struct Fields
    {
      const BondLanes &
      operator[](const unsigned int f) const
      {
        return v[f];
      }
      BondLanes v[n_fields];
    };

    template <unsigned int n_fields>
    static Fields<n_fields>
    fields(const double *records, const std::int32_t *j)
    {
      Fields<n_fields> out;
      transpose_records(records, j, out.v);
      return out;
    }

    /// From node records of @p n_fields doubles (4 or 8, aligned to their
    /// size): out[f] lane l = records[n_fields j_l + f] for the lanes'
    /// nodes @p j. One load per lane and a transpose in registers: a gather
    /// instruction per field cost about as much as the scalar loads it
    /// replaces on the AMD EPYC (Zen 5) this was measured on.
    template <unsigned int n_fields>
    static void
    transpose_records(const double       *records,
                      const std::int32_t *j,
                      BondLanes (&out)[n_fields])
    {
      static_assert(n_fields == 4 || n_fields == 8, "records of 32 or 64 B");
#  if defined(__AVX512F__)
      if constexpr (n_fields == 8)
        {
          __m512d r[8], t[8], s[8];
          for (unsigned int l = 0; l < 8; ++l)
            r[l] = _mm512_load_pd(records + std::size_t(8) * j[l]);
          // Pairs of lanes: t[2p] = (r[2p][0], r[2p+1][0], r[2p][2], ...),
          // t[2p+1] the same of the odd fields.
          for (unsigned int p = 0; p < 4; ++p)
            {
              t[2 * p]     = _mm512_unpacklo_pd(r[2 * p], r[2 * p + 1]);
              t[2 * p + 1] = _mm512_unpackhi_pd(r[2 * p], r[2 * p + 1]);
            }
          // Quads of lanes: s[4q + k] holds fields k and k + 4 of lanes
          // 4q..4q+3 (128-bit blocks 0, 2 or 1, 3 of two pairs).
          for (unsigned int q = 0; q < 2; ++q)
            for (unsigned int odd = 0; odd < 2; ++odd)
              {
                const __m512d a = t[4 * q + odd], b = t[4 * q + 2 + odd];
                s[4 * q + odd]     = _mm512_shuffle_f64x2(a, b, 0x88);
                s[4 * q + 2 + odd] = _mm512_shuffle_f64x2(a, b, 0xdd);
              }
          for (unsigned int k = 0; k < 4; ++k)
            {
              out[k].v     = _mm512_shuffle_f64x2(s[k], s[4 + k], 0x88);
              out[k + 4].v = _mm512_shuffle_f64x2(s[k], s[4 + k], 0xdd);
            }
        }
      else
        {
          // Two lanes' records per register: r[p] = (lane 2p, lane 2p+1).
          __m512d r[4], q[4];
          for (unsigned int p = 0; p < 4; ++p)
            r[p] = _mm512_insertf64x4(_mm512_zextpd256_pd512(_mm256_load_pd(
                                        records + std::size_t(4) * j[2 * p])),
                                      _mm256_load_pd(records + std::size_t(4) *
                                                                 j[2 * p + 1]),
                                      1);
          // Four lanes: q[2h] = fields 0, 1 of lanes 4h..4h+3, q[2h+1]
          // fields 2, 3.
          const __m512i low  = _mm512_set_epi64(13, 9, 5, 1, 12, 8, 4, 0);
          const __m512i high = _mm512_set_epi64(15, 11, 7, 3, 14, 10, 6, 2);
          for (unsigned int h = 0; h < 2; ++h)
            {
              q[2 * h] = _mm512_permutex2var_pd(r[2 * h], low, r[2 * h + 1]);
              q[2 * h + 1] =
                _mm512_permutex2var_pd(r[2 * h], high, r[2 * h + 1]);
            }
          for (unsigned int k = 0; k < 2; ++k)
            {
              out[2 * k].v     = _mm512_shuffle_f64x2(q[k], q[2 + k], 0x44);
              out[2 * k + 1].v = _mm512_shuffle_f64x2(q[k], q[2 + k], 0xee);
            }
        }
#  else
      for (unsigned int half = 0; half < 2; ++half)
        for (unsigned int part = 0; part < n_fields / 4; ++part)
          {
            // Fields 4 part .. 4 part + 3 of lanes 4 half .. 4 half + 3.
            __m256d r[4];
            for (unsigned int l = 0; l < 4; ++l)
              r[l] = _mm256_load_pd(
                records + std::size_t(n_fields) * j[4 * half + l] + 4 * part);
            const __m256d t0          = _mm256_unpacklo_pd(r[0], r[1]),
                          t1          = _mm256_unpackhi_pd(r[0], r[1]),
                          t2          = _mm256_unpacklo_pd(r[2], r[3]),
                          t3          = _mm256_unpackhi_pd(r[2], r[3]);
            out[4 * part].v[half]     = _mm256_permute2f128_pd(t0, t2, 0x20);
            out[4 * part + 1].v[half] = _mm256_permute2f128_pd(t1, t3, 0x20);
            out[4 * part + 2].v[half] = _mm256_permute2f128_pd(t0, t2, 0x31);
            out[4 * part + 3].v[half] = _mm256_permute2f128_pd(t1, t3, 0x31);
          }
#  endif
    }

    friend BondLanes
    operator+(const BondLanes &a, const BondLanes &b)
    {
      return apply(a, b, [](auto x, auto y) { return x + y; });
    }

    friend BondLanes
    operator-(const BondLanes &a, const BondLanes &b)
    {
      return apply(a, b, [](auto x, auto y) { return x - y; });
    }

    friend BondLanes
    operator*(const BondLanes &a, const BondLanes &b)
    {
      return apply(a, b, [](auto x, auto y) { return x * y; });
    }

  private:
    // GCC's vector types take the arithmetic operators lane by lane.
    template <typename Operation>
    static BondLanes
    apply(const BondLanes &a, const BondLanes &b, const Operation &op)
    {
      BondLanes out;
#  if defined(__AVX512F__)
      out.v = op(a.v, b.v);
#  else
      out.v[0] = op(a.v[0], b.v[0]);
      out.v[1] = op(a.v[1], b.v[1]);
#  endif
      return out;
    }

#  if defined(__AVX512F__)
    __m512d v;
#  else
    __m256d v[2];
#  endif
  };
} // namespace hfpd

#endif
#endif
