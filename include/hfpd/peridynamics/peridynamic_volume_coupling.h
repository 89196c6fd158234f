// hfpd: a pore-pressure force and a fluid volume that are each other's
// transpose on the PD families ('Solid/Pore pressure force = peridynamic
// dilatation'). The fluid measures the skeleton's volume change at node i
// by the nonlocal dilatation
//   theta_i = sum_j w V_j (K_i^{-1} xi) . (u_j - u_i),
//   K_i     = sum_j w V_j xi (x) xi      (the shape tensor, all bonds),
// which is exact (div u) for every linear u, also where a side truncates
// the family; with a whole, symmetric family K_i = (m_i/d) I, and theta_i
// is the OSB dilatation of OsbForceState. The force is its work-conjugate,
// F^p = D^T p with (D u)_i = alpha V_i theta_i:
//   F^p_i = -alpha V_i sum_j w V_j (p_i K_i^{-1} + p_j K_j^{-1}) xi,
// the paper's pore force (Eq. 1.17 with d/m_i) wherever both families are
// whole, corrected where they are not. (The OSB dilatation itself, d/m_i
// in place of K_i^{-1}, is off by up to 17 % for a strain along a side at
// one dx from it: tests/pd/dilatation_adjoint.)
#ifndef hfpd_peridynamic_volume_coupling_h
#define hfpd_peridynamic_volume_coupling_h

#include <deal.II/base/tensor.h>

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <cstdint>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class PeridynamicVolumeCoupling
  {
  public:
    /// The shape tensors of the nodes with families (owned and those of
    /// the halo that have one).
    explicit PeridynamicVolumeCoupling(const PeridynamicSolid<dim> &solid);

    /// Row i (owned) of D: @p columns the local nodes (i, then its family),
    /// @p values dim entries per column, alpha V_i dtheta_i/du_column.
    void
    volume_row(const std::size_t          i,
               const double               alpha,
               std::vector<std::int32_t> &columns,
               std::vector<double>       &values) const;

    /// Rows dim i + e (owned i) of D^T, the force per pressure: @p columns
    /// the local nodes (i, then its family), @p values dim entries per
    /// column, dF^p_i/dp_column.
    void
    force_row(const std::size_t          i,
              const double               alpha,
              std::vector<std::int32_t> &columns,
              std::vector<double>       &values) const;

  private:
    /// Row i with bond k's coefficients of columns i and j, scale w V_k
    /// times @p pair(j, xi) (two vectors).
    template <typename Pair>
    void
    fill_row(const std::size_t          i,
             const double               scale,
             std::vector<std::int32_t> &columns,
             std::vector<double>       &values,
             const Pair                &pair) const;

    const PeridynamicSolid<dim> &solid;
    std::vector<Tensor<2, dim>>  inverse_shape; // K_i^{-1}
  };
} // namespace hfpd

#endif
