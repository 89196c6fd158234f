#include <hfpd/coupling/crack_aperture.h>

#include <cmath>

namespace hfpd
{
  template <int dim>
  double
  bond_aperture(const Tensor<1, dim> &xi,
                const Tensor<1, dim> &eta,
                const double          s_c,
                bool                 &counts)
  {
    const double length   = xi.norm();
    const double deformed = (xi + eta).norm();
    // |xi + eta| cos(beta) is the deformed bond projected on the original
    // direction, so a_ij = eta . xi/|xi| without any angle evaluated.
    const double a = eta * xi / length;
    counts         = (deformed - length) / length >= s_c && a >= 0;
    return a;
  }

  template <int dim>
  void
  compute_node_apertures(const PeridynamicSolid<dim>   &solid,
                         const std::vector<double>     &u,
                         const double                   s_c,
                         TrilinosWrappers::MPI::Vector &node_aperture)
  {
    const BondFamilies &bonds = solid.families();
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        double       sum = 0;
        unsigned int n   = 0;
        for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
          if (bonds.broken[k])
            {
              const std::size_t j = bonds.neighbour[k];
              Tensor<1, dim>    xi, eta;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  xi[d]  = solid.position[j][d] - solid.position[i][d];
                  eta[d] = u[dim * j + d] - u[dim * i + d];
                }
              bool         counts = false;
              const double a      = bond_aperture(xi, eta, s_c, counts);
              if (counts)
                {
                  sum += a;
                  ++n;
                }
            }
        node_aperture[solid.global_index[i]] = n > 0 ? sum / n : 0.;
      }
  }

  template double
  bond_aperture<2>(const Tensor<1, 2> &,
                   const Tensor<1, 2> &,
                   const double,
                   bool &);
  template double
  bond_aperture<3>(const Tensor<1, 3> &,
                   const Tensor<1, 3> &,
                   const double,
                   bool &);
  template void
  compute_node_apertures<2>(const PeridynamicSolid<2> &,
                            const std::vector<double> &,
                            const double,
                            TrilinosWrappers::MPI::Vector &);
  template void
  compute_node_apertures<3>(const PeridynamicSolid<3> &,
                            const std::vector<double> &,
                            const double,
                            TrilinosWrappers::MPI::Vector &);
} // namespace hfpd
