// hfpd: the two bond loops of the OSB force state (OsbForceState), over a
// SlicedBondLayout: the dilatation and the internal force. They are in a
// file of their own, free of deal.II's headers, so that it alone can be
// compiled for the building machine's vector instructions
// (HFPD_NATIVE_ARCH) while the rest of the library stays portable.
#ifndef hfpd_osb_bond_kernels_h
#define hfpd_osb_bond_kernels_h

#include <hfpd/peridynamics/sliced_bond_layout.h>

#include <cstddef>
#include <cstdint>

namespace hfpd
{
  namespace osb_bond_kernels
  {
    /// What the loops read of a node j, in one record per local node
    /// (aligned to its size), so that a bond fetches one cache line: the
    /// position and the displacement, and in 3D theta_j/m_j (the force
    /// loop's; in 2D it would double the record, and is read apart).
    template <int dim>
    struct Record
    {
      static constexpr unsigned int size     = dim == 2 ? 4 : 8;
      static constexpr unsigned int position = 0, displacement = dim,
                                    theta_over_m = 2 * dim;
      static constexpr bool has_theta_over_m     = 2 * dim < size;
    };

    /// The layout, the node records, and per slot of the layout
    /// @p intact_weight (mu w V_j, zero on the padding).
    struct Bonds
    {
      const SlicedBondLayout &layout;
      const double           *records;
      const double           *intact_weight;
      /// theta_j/m_j per local node, where Record has no room for it.
      const double *theta_over_m;
    };

    /// theta_i = d sum_j mu w V_j xi . eta / m_i for the nodes of chunks
    /// [@p begin, @p end), in the order and with the operations of the
    /// scalar loop (the same bits).
    template <int dim>
    void
    dilatation(const Bonds      &bonds,
               const std::size_t begin,
               const std::size_t end,
               const double     *inv_m,
               const double      d,
               double           *theta);

    /// F_i = V_i sum_j [K_ij xi . eta + c (theta_i/m_i + theta_j/m_j) mu w
    /// V_j] xi for the owned nodes of chunks [@p begin, @p end) that are PD
    /// nodes (@p peridynamic), with the per-slot @p stiffness K_ij = b
    /// (1/m_i + 1/m_j) mu w V_j/|xi|^2.
    template <int dim>
    void
    internal_force(const Bonds        &bonds,
                   const std::size_t   begin,
                   const std::size_t   end,
                   const double       *stiffness,
                   const double        c,
                   const double       *volume,
                   const std::uint8_t *peridynamic,
                   double             *force);
  } // namespace osb_bond_kernels
} // namespace hfpd

#endif
