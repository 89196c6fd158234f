// hfpd: the crack aperture from broken bonds (paper Sect. 3.3, Algorithm 1).
//
// A broken bond xi_ij whose ends moved apart by eta_ij contributes
//   a_ij = |xi + eta| cos(beta) - |xi| = eta . xi/|xi|   (Eq. 3.14),
// the part of the relative displacement along the bond's original
// direction: beta is the angle between the original and the deformed bond.
// Sliding across a closed crack (eta normal to xi) gives a_ij = 0, and
// faces pressed together give a_ij < 0; neither opens the crack. A bond
// counts where its stretch is at least s_c and a_ij >= 0; the node's
// aperture is the mean over the bonds that count (zero if none does).
#ifndef hfpd_crack_aperture_h
#define hfpd_crack_aperture_h

#include <deal.II/base/tensor.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// a_ij of Eq. 3.14 for the original bond @p xi and the relative
  /// displacement @p eta = u_j - u_i, and whether it counts in Algorithm 1
  /// (stretch >= @p s_c and a_ij >= 0).
  template <int dim>
  double
  bond_aperture(const Tensor<1, dim> &xi,
                const Tensor<1, dim> &eta,
                const double          s_c,
                bool                 &counts);

  /// Algorithm 1 at every owned node of @p solid, from its broken bonds
  /// under the displacement @p u (dim values per local node, halo filled):
  /// the owned entries of the Q1 vector @p node_aperture (the caller
  /// compresses and ghosts it).
  template <int dim>
  void
  compute_node_apertures(const PeridynamicSolid<dim>   &solid,
                         const std::vector<double>     &u,
                         const double                   s_c,
                         TrilinosWrappers::MPI::Vector &node_aperture);
} // namespace hfpd

#endif
