// hfpd: the ordinary state-based PD force state, linearised (small
// displacements, Sarego et al. 2016), in plane strain and in 3D.
//
// With xi = x_j - x_i, eta = u_j - u_i, w V_j the bond's weighted volume
// and mu_ij = 1 for an intact bond (0 for a broken one):
//   m_i     = sum_j w V_j |xi|^2                      (all bonds, reference)
//   theta_i = (d/m_i) sum_j mu_ij w V_j xi . eta      (d = 2 or 3)
//   t_ij    = mu_ij (w/m_i) [c theta_i |xi| + b e_ij], e_ij = xi . eta/|xi|
// where plane strain (physics.md section 2, the paper's Eq. 1.13_1 with its
// e^d = e - theta |xi|/3 written out) has b = 8 mu, c = 2 (lambda - mu), and
// 3D (Eq. 1.13) b = 15 mu, c = 3 kappa - 5 mu. The nodal force is
//   F_i = V_i sum_j (t_ij + t_ji) xi/|xi| V_j,
// and the pore-pressure state (Eq. 1.17 with erratum E3: d alpha, not
// 3 alpha, in plane strain) acts on all bonds, broken or not:
//   F^p_i = -d V_i sum_j w V_j (alpha p_i/m_i + alpha p_j/m_j) xi,
// which is -alpha grad p for a smooth p and zero for a uniform one; alpha
// is the rock's on intact bonds and the crack's (1, erratum E13) on broken
// ones, which carry the crack's pressure: the larger of the two nodal
// pressures, or that of the more damaged end ('Solid/Broken bond
// pressure').
// A uniform strain gives the collapsed stress lambda tr(eps) I + 2 mu eps.
// In a hybrid solid the rows of finite element vertices are those of
// FiniteElementRows (every method below hands them over), whose pore force
// takes the rock's alpha.
#ifndef hfpd_osb_force_state_h
#define hfpd_osb_force_state_h

#include <deal.II/base/aligned_vector.h>
#include <deal.II/base/symmetric_tensor.h>

#include <hfpd/peridynamics/peridynamic_solid.h>
#include <hfpd/peridynamics/sliced_bond_layout.h>
#include <hfpd/peridynamics/solid_parameters.h>

#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class FiniteElementRows;

  template <int dim>
  class OsbForceState
  {
  public:
    /// Weighted volumes from each node's own (full, reference) family.
    OsbForceState(const PeridynamicSolid<dim> &solid,
                  const double                 youngs_modulus,
                  const double                 poissons_ratio);

    /// Refresh the per-bond coefficients after bonds broke.
    void
    update_broken_bonds();

    /// Rebuild the finite element vertices' rows after some of them became
    /// PD nodes (PeridynamicZoneGrowth), and the holes' wall loads (a
    /// collective call).
    void
    update_peridynamic_nodes();

    /// Dilatation theta of the nodes with families, from @p u (dim values
    /// per local node, halo filled). Like internal_force(), it fills the
    /// object's scratch records: not for concurrent calls on one object.
    void
    dilatation(const std::vector<double> &u, std::vector<double> &theta) const;

    /// Nodal internal force F_i (dim per owned node) from @p u and the
    /// dilatation of dilatation(u).
    void
    internal_force(const std::vector<double> &u,
                   const std::vector<double> &theta,
                   std::vector<double>       &force) const;

    /// The Biot coefficients of the pore-pressure force: on intact bonds
    /// the matrix's (the rock's alpha_r, 0 allowed), on broken bonds the
    /// crack's: the fluid in a crack pushes its faces with its full
    /// pressure (1; physics.md erratum E13).
    struct BiotCoefficients
    {
      double             intact = 1;
      double             broken = 1;
      BrokenBondPressure crack  = BrokenBondPressure::larger_end;

      /// A rock of Biot coefficient @p alpha_r with fluid-filled cracks
      /// whose pressure is on broken bonds as @p rule says.
      static BiotCoefficients
      rock(const double             alpha_r,
           const BrokenBondPressure rule = BrokenBondPressure::larger_end)
      {
        return {alpha_r, 1., rule};
      }
      /// No PD pore-pressure force (the finite element one acts instead).
      static BiotCoefficients
      none()
      {
        return {0., 0., BrokenBondPressure::larger_end};
      }
    };

    /// Add the pore-pressure force to @p force, from the pore pressure
    /// @p p at every node with a family (halo filled) and the Biot
    /// coefficients @p biot.
    void
    add_pore_pressure_force(const std::vector<double> &p,
                            std::vector<double>       &force,
                            const BiotCoefficients    &biot = {}) const;

    /// Derivative of the pore-pressure force of owned node i with respect
    /// to p at the nodes it couples to (i itself, then its neighbours):
    /// @p columns gets the local nodes, @p values dim entries per column,
    /// dF^p_i/dp_k. On a broken bond the derivative goes to the ends as
    /// their shares of the crack pressure (crack_share(): with the larger
    /// end's rule the force is piecewise linear, and this is the
    /// derivative of the branch at @p p).
    void
    pore_pressure_row(const std::size_t          i,
                      const std::vector<double> &p,
                      std::vector<std::int32_t> &columns,
                      std::vector<double>       &values,
                      const BiotCoefficients    &biot = {}) const;

    /// Row i of the tangent K = -dF/du (owned i): the local column nodes
    /// and their dim x dim blocks (row-major), both resized by the call.
    /// Thread-safe with one @p slot vector (n_local_nodes entries of -1)
    /// per thread. Without @p with_dilatation only the bond part B (the
    /// b term, coupling i to its family within delta) is returned: a
    /// stiffness close to K (for nu < 1/4 it is the stiffer of the two, by
    /// (2 mu)/(lambda + mu) = 1.2 in bulk at nu = 0.2 in plane strain) on a
    /// seventh of the entries, which the matrix-free Newton solver uses to
    /// build its multigrid preconditioner.
    void
    tangent_row(const std::size_t          i,
                std::vector<std::int32_t> &columns,
                std::vector<double>       &blocks,
                std::vector<std::int32_t> &slot,
                const bool                 with_dilatation = true) const;

    /// Local nodes coupled to node i by the tangent (within 2 delta,
    /// counting broken bonds, so that the pattern never changes), or by
    /// its bond part alone (the family, within delta).
    void
    tangent_pattern(const std::size_t          i,
                    std::vector<std::int32_t> &columns,
                    std::vector<std::int32_t> &slot,
                    const bool                 with_dilatation = true) const;

    /// Collapsed (Cauchy) stress of owned node i, sum_j t_ij xi (x) xi/|xi|
    /// V_j: plane-strain or 3D Hooke's law for a uniform strain.
    SymmetricTensor<2, dim>
    collapsed_stress(const std::size_t          i,
                     const std::vector<double> &u,
                     const std::vector<double> &theta) const;

    /// Weighted volume of node i.
    double
    weighted_volume(const std::size_t i) const
    {
      return m[i];
    }

    /// The total normal force that a unit pressure on the bonds through
    /// hole @p h puts on the wall's nodes, over the wall's area: above 1
    /// on a curved wall. With 'Geometry/Hole load correction' those bonds
    /// carry the pressure divided by it.
    double
    hole_wall_load(const unsigned int h) const
    {
      return hole_load[h];
    }

    /// The constants b and c of the force state, and d.
    const double b, c, d;

  private:
    /// hole_scale from the families (a collective call).
    void
    calibrate_hole_loads();

    /// The factor on the crack pressure of a broken bond of code @p cut
    /// (BondFamilies::broken).
    double
    broken_bond_scale(const std::uint8_t cut) const
    {
      return cut >= 2 ? hole_scale[cut - 2] : 1.;
    }

    /// The share of p_i in the crack pressure of the broken bond from i to
    /// j (that of p_j is 1 minus it).
    double
    crack_share(const std::size_t          i,
                const std::size_t          j,
                const std::vector<double> &p,
                const BiotCoefficients    &biot) const
    {
      if (biot.crack == BrokenBondPressure::larger_end)
        return p[i] >= p[j] ? 1. : 0.;
      // Damage differs by at least one bond's share where it differs at
      // all; below that it is round-off of equal families.
      const double tie = 1e-9, d_i = solid.damage[i], d_j = solid.damage[j];
      return d_i > d_j + tie ? 1. : (d_j > d_i + tie ? 0. : 0.5);
    }

    const PeridynamicSolid<dim> &solid;
    const double                 youngs_modulus, poissons_ratio;
    /// The finite element vertices' rows; null when every node is PD.
    std::shared_ptr<const FiniteElementRows<dim>> fe_rows;
    std::vector<double>                           m, inv_m;
    std::vector<double>                           hole_load, hole_scale;
    /// The families in the layout of the vectorised bond loops
    /// (osb_bond_kernels).
    SlicedBondLayout layout;
    // Per slot of the layout, zero once broken (and on the padding), so
    // that the force loops need neither a branch nor a division: mu w V_j
    // and the bond's stiffness b (1/m_i + 1/m_j) mu w V_j/|xi|^2.
    std::vector<double>         intact_weight, intact_stiffness;
    mutable std::vector<double> theta_over_m; // scratch of internal_force
    /// Scratch of the bond loops: osb_bond_kernels::Record<dim> of every
    /// local node (positions set once, u and theta/m by each call), 64-byte
    /// aligned.
    mutable AlignedVector<double> records;

    /// Copy @p u (and @p theta_m, in 3D) into the records.
    void
    fill_records(const std::vector<double> &u,
                 const std::vector<double> *theta_m = nullptr) const;
  };
} // namespace hfpd

#endif
