// The vectorised bond loops of OsbForceState (osb_bond_kernels over a
// SlicedBondLayout) against plain scalar loops over the CSR families that
// branch on the broken flag and divide by |xi|^2 bond by bond (the force
// state's formulas as its header writes them), on a 2D plate and a 3D box,
// each with an initial crack and with the bonds broken that a smooth,
// non-affine u stretches most. Prints the bonds broken, the padding of the
// layout, and whether the dilatation (every node with a family, the halo's
// included) and the internal force (owned nodes) agree with the scalar
// loops to 1e-12 of their largest value.
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_force_state.h>
#include <hfpd/peridynamics/sliced_bond_layout.h>

#include <cmath>

#include "../pd_setup.h"

using namespace dealii;

namespace
{
  template <int dim>
  std::string
  scene_text()
  {
    if (dim == 2)
      return cracked_plate();
    return "set Dimension = 3\nsubsection Geometry\n"
           " set Lower left corner = 0, 0, 0\n"
           " set Upper right corner = 0.1, 0.1, 0.1\n"
           " set Grid spacing dx = 0.01\nend\n"
           "subsection Cracks\n"
           " set Initial planar cracks = disc: 0.05, 0.05, 0.055 : 0, 0, 1 "
           ": 0.03\nend\n";
  }

  /// max_k |a_k - b_k| over max_k |b_k| over all ranks.
  double
  relative_difference(const std::vector<double> &a,
                      const std::vector<double> &b,
                      const std::size_t          n)
  {
    double difference = 0, size = 0;
    for (std::size_t k = 0; k < n; ++k)
      {
        difference = std::max(difference, std::abs(a[k] - b[k]));
        size       = std::max(size, std::abs(b[k]));
      }
    return Utilities::MPI::max(difference, MPI_COMM_WORLD) /
           Utilities::MPI::max(size, MPI_COMM_WORLD);
  }

  template <int dim>
  void
  check(std::ofstream &log)
  {
    PdSetup<dim>        setup(scene_text<dim>());
    auto               &solid = *setup.solid;
    const auto         &x     = solid.position;
    std::vector<double> u(dim * solid.n_local_nodes());
    for (std::size_t i = 0; i < solid.n_local_nodes(); ++i)
      for (unsigned int e = 0; e < dim; ++e)
        u[dim * i + e] = 1e-4 * std::sin(37 * x[i][0] + 1.3 * e) *
                         std::cos(29 * x[i][1] + 0.7 * e + 11 * x[i][dim - 1]);
    // Bonds broken after the force state was built, as in a solve.
    hfpd::OsbForceState<dim> osb(solid, 1e9, 0.25);
    const double             s_c =
      0.8 * solid.largest_intact_stretch(u).stretch; // breaks a few bonds
    const auto newly_broken = solid.break_bonds(u, s_c);
    osb.update_broken_bonds();

    std::vector<double> theta, force;
    osb.dilatation(u, theta);
    osb.internal_force(u, theta, force);

    // The scalar loops.
    const auto &bonds = solid.families();
    const auto  xi_of = [&](const std::size_t i, const std::size_t j) {
      Tensor<1, dim> xi;
      for (unsigned int e = 0; e < dim; ++e)
        xi[e] = x[j][e] - x[i][e];
      return xi;
    };
    const auto eta_of = [&](const std::size_t i, const std::size_t j) {
      Tensor<1, dim> eta;
      for (unsigned int e = 0; e < dim; ++e)
        eta[e] = u[dim * j + e] - u[dim * i + e];
      return eta;
    };
    std::vector<double> theta_ref(solid.n_family_nodes(), 0.);
    for (std::size_t i = 0; i < theta_ref.size(); ++i)
      {
        for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
          if (!bonds.broken[k])
            {
              const std::size_t j = bonds.neighbour[k];
              theta_ref[i] +=
                bonds.weighted_volume[k] * (xi_of(i, j) * eta_of(i, j));
            }
        theta_ref[i] *= osb.d / osb.weighted_volume(i);
      }
    std::vector<double> force_ref(dim * solid.n_owned_nodes(), 0.);
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
        if (!bonds.broken[k])
          {
            const std::size_t    j   = bonds.neighbour[k];
            const Tensor<1, dim> xi  = xi_of(i, j);
            const double         wv  = bonds.weighted_volume[k];
            const double         m_i = osb.weighted_volume(i),
                         m_j         = osb.weighted_volume(j);
            const double s =
              osb.b * (1 / m_i + 1 / m_j) * wv * (xi * eta_of(i, j)) /
                xi.norm_square() +
              osb.c * (theta_ref[i] / m_i + theta_ref[j] / m_j) * wv;
            for (unsigned int e = 0; e < dim; ++e)
              force_ref[dim * i + e] += solid.volume[i] * s * xi[e];
          }

    hfpd::SlicedBondLayout layout;
    layout.reinit(bonds, solid.n_owned_nodes());
    const double padding =
      Utilities::MPI::max(layout.padding_ratio(), MPI_COMM_WORLD);
    log << dim << "D, " << solid.node_dof_handler().n_dofs() << " nodes, "
        << solid.n_global_bonds() << " bonds, " << newly_broken
        << " broken by stretch:" << std::endl
        << "  slots per bond below 1.5: " << (padding < 1.5 ? "yes" : "no")
        << std::endl
        << "  dilatation against the scalar loop within 1e-12: "
        << (relative_difference(theta, theta_ref, theta_ref.size()) < 1e-12 ?
              "yes" :
              "no")
        << std::endl
        << "  internal force against the scalar loop within 1e-12: "
        << (relative_difference(force, force_ref, force_ref.size()) < 1e-12 ?
              "yes" :
              "no")
        << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  check<2>(log);
  check<3>(log);
}
