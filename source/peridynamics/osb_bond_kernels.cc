// GCC 12 warns that its own AVX-512 intrinsics (insert, shuffle) read an
// uninitialised register (their unused merge source): not ours to fix.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

#include <hfpd/peridynamics/bond_lanes.h>
#include <hfpd/peridynamics/osb_bond_kernels.h>
#include <hfpd/peridynamics/scalar_lane.h>

// Compiled with -ffp-contract=off (CMakeLists.txt): a fused multiply-add
// would round differently from the scalar loops these replaced, and a bond
// at its critical stretch could then break in one build and not another.

namespace hfpd
{
  namespace osb_bond_kernels
  {
    namespace
    {
#if defined(__AVX512F__) || defined(__AVX2__)
      using Lanes = BondLanes; // a chunk's lanes at once
#else
      using Lanes = ScalarLane; // one lane after the other
#endif
      constexpr unsigned int width = SlicedBondLayout::width;
      static_assert(width % Lanes::width == 0, "whole chunks");

      /// A chunk's nodes, one per lane; the lanes past its end repeat its
      /// first node (their results are not written).
      struct Chunk
      {
        Chunk(const SlicedBondLayout &layout, const std::size_t c)
          : first(layout.first_node[c])
          , n_lanes(layout.first_node[c + 1] - first)
          , slots(layout.offset[c])
          , length(layout.length(c))
        {
          for (unsigned int l = 0; l < width; ++l)
            node[l] = first + (l < n_lanes ? l : 0);
        }

        /// Call f(l) for the first lane of each group of Lanes::width
        /// lanes in use.
        template <typename F>
        void
        for_each_lane_group(const F &f) const
        {
          for (unsigned int l = 0; l < (Lanes::width == 1 ? n_lanes : 1);
               l += Lanes::width)
            f(l);
        }

        std::size_t  first;
        unsigned int n_lanes;
        std::size_t  slots, length;
        std::int32_t node[width];
      };

      /// xi and xi . eta of the bonds from the lanes' nodes (records @p i)
      /// to their neighbours (records @p j), summed from zero in the scalar
      /// loop's order: the same bits, the sign of zero included.
      // Inlined by force: GCC 12 at -O2 calls it once per bond otherwise.
      template <int dim, typename Fields>
      [[gnu::always_inline]] inline Lanes
      bond_vectors(const Fields &j, const Fields &i, Lanes (&xi)[dim])
      {
        using R      = Record<dim>;
        Lanes xi_eta = Lanes::broadcast(0.);
        for (unsigned int e = 0; e < dim; ++e)
          {
            xi[e]  = j[R::position + e] - i[R::position + e];
            xi_eta = xi_eta +
                     xi[e] * (j[R::displacement + e] - i[R::displacement + e]);
          }
        return xi_eta;
      }
    } // namespace

    template <int dim>
    void
    dilatation(const Bonds      &bonds,
               const std::size_t begin,
               const std::size_t end,
               const double     *inv_m,
               const double      d,
               double           *theta)
    {
      constexpr unsigned int n_fields = Record<dim>::size;
      const auto            &layout   = bonds.layout;
      // Locals, so that the compiler need not reload them after each store.
      const double *const       records   = bonds.records;
      const double *const       weight    = bonds.intact_weight;
      const std::int32_t *const neighbour = layout.neighbour.data();
      for (std::size_t c = begin; c < end; ++c)
        {
          const Chunk chunk(layout, c);
          double      lanes[width];
          chunk.for_each_lane_group([&](const unsigned int l) {
            const auto own =
              Lanes::template fields<n_fields>(records, chunk.node + l);
            Lanes xi[dim];
            Lanes sum = Lanes::broadcast(0.);
            for (std::size_t t = 0; t < chunk.length; ++t)
              {
                const std::size_t slot = chunk.slots + t * width + l;
                const auto        other =
                  Lanes::template fields<n_fields>(records, neighbour + slot);
                sum = sum + Lanes::load(weight + slot) *
                              bond_vectors<dim>(other, own, xi);
              }
            sum.store(lanes + l);
          });
          for (unsigned int l = 0; l < chunk.n_lanes; ++l)
            theta[chunk.first + l] = d * lanes[l] * inv_m[chunk.first + l];
        }
    }

    template <int dim>
    void
    internal_force(const Bonds        &bonds,
                   const std::size_t   begin,
                   const std::size_t   end,
                   const double       *stiffness,
                   const double        c,
                   const double       *volume,
                   const std::uint8_t *peridynamic,
                   double             *force)
    {
      using R                             = Record<dim>;
      constexpr unsigned int    n_fields  = R::size;
      const auto               &layout    = bonds.layout;
      const Lanes               c_lanes   = Lanes::broadcast(c);
      const double *const       records   = bonds.records;
      const double *const       weight    = bonds.intact_weight;
      const double *const       theta_m   = bonds.theta_over_m;
      const std::int32_t *const neighbour = layout.neighbour.data();
      for (std::size_t ch = begin; ch < end; ++ch)
        {
          const Chunk chunk(layout, ch);
          double      lanes[dim][width];
          chunk.for_each_lane_group([&](const unsigned int l) {
            const auto own =
              Lanes::template fields<n_fields>(records, chunk.node + l);
            Lanes       xi[dim], f[dim];
            const Lanes theta_m_i = R::has_theta_over_m ?
                                      own[R::theta_over_m % n_fields] :
                                      Lanes::gather(theta_m, chunk.node + l);
            for (unsigned int e = 0; e < dim; ++e)
              f[e] = Lanes::broadcast(0.);
            for (std::size_t t = 0; t < chunk.length; ++t)
              {
                const std::size_t   slot = chunk.slots + t * width + l;
                const std::int32_t *j    = neighbour + slot;
                const auto other = Lanes::template fields<n_fields>(records, j);
                const Lanes xi_eta    = bond_vectors<dim>(other, own, xi);
                const Lanes theta_m_j = R::has_theta_over_m ?
                                          other[R::theta_over_m % n_fields] :
                                          Lanes::gather(theta_m, j);
                const Lanes s         = Lanes::load(stiffness + slot) * xi_eta +
                                c_lanes * (theta_m_i + theta_m_j) *
                                  Lanes::load(weight + slot);
                for (unsigned int e = 0; e < dim; ++e)
                  f[e] = f[e] + s * xi[e];
              }
            for (unsigned int e = 0; e < dim; ++e)
              f[e].store(lanes[e] + l);
          });
          for (unsigned int l = 0; l < chunk.n_lanes; ++l)
            {
              const std::size_t i = chunk.first + l;
              if (peridynamic[i]) // the others are finite element rows
                for (unsigned int e = 0; e < dim; ++e)
                  force[dim * i + e] = volume[i] * lanes[e][l];
            }
        }
    }

#define HFPD_INSTANTIATE(dim)                             \
  template void dilatation<dim>(const Bonds &,            \
                                std::size_t,              \
                                std::size_t,              \
                                const double *,           \
                                double,                   \
                                double *);                \
  template void internal_force<dim>(const Bonds &,        \
                                    std::size_t,          \
                                    std::size_t,          \
                                    const double *,       \
                                    double,               \
                                    const double *,       \
                                    const std::uint8_t *, \
                                    double *);
    HFPD_INSTANTIATE(2)
    HFPD_INSTANTIATE(3)
#undef HFPD_INSTANTIATE
  } // namespace osb_bond_kernels
} // namespace hfpd
