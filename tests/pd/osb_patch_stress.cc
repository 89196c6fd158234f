// Patch tests of the OSB force state (physics.md section 2): the collapsed
// stress of an interior node at m = 3 for a uniform strain against
// plane-strain (and 3D) Hooke's law, E = 210 GPa, nu = 0.3. Targets:
// uniaxial within 1 %, pure shear within 2.5 %, isotropic to round-off.
// Also: a rigid-body motion (translation and infinitesimal rotation) gives
// zero force, and theta equals tr(eps) for an isotropic strain. Each with
// the paper's quadrature (whole volumes) and with partial volumes.
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_force_state.h>

#include "../pd_setup.h"

using namespace dealii;

template <int dim>
void
check(std::ofstream &log, const std::string &volume_correction)
{
  const std::string        upper = dim == 2 ? "0.2, 0.2" : "0.2, 0.2, 0.2";
  const std::string        lower = dim == 2 ? "0, 0" : "0, 0, 0";
  PdSetup<dim>             setup("set Dimension = " + std::to_string(dim) +
                     "\nsubsection Geometry\n set Lower left corner = " +
                     lower + "\n set Upper right corner = " + upper +
                     "\n set Grid spacing dx = 0.02\nend\n"
                                 "subsection Peridynamics\n set Volume correction = " +
                     volume_correction + "\nend\n");
  const auto              &solid = *setup.solid;
  hfpd::OsbForceState<dim> forces(solid, 210e9, 0.3);
  const double             lambda = 210e9 * 0.3 / (1.3 * 0.4), mu = 210e9 / 2.6;
  Point<dim>               centre;
  for (unsigned int d = 0; d < dim; ++d)
    centre[d] = 0.1;
  const long i = setup.owned_node_at(centre);

  log << dim << "D, m = 3, volume correction " << volume_correction
      << ", interior node, family of "
      << (i >= 0 ? solid.families().family_size(i) : 0) << std::endl;
  const auto apply = [&](const SymmetricTensor<2, dim> &eps, const char *name) {
    std::vector<double> u(dim * solid.n_local_nodes()), theta;
    for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
      {
        const Tensor<1, dim> v = eps * (solid.position[k] - centre);
        for (unsigned int d = 0; d < dim; ++d)
          u[dim * k + d] = v[d];
      }
    forces.dilatation(u, theta);
    const SymmetricTensor<2, dim> hooke =
      lambda * trace(eps) * unit_symmetric_tensor<dim>() + 2 * mu * eps;
    double worst = 0, theta_error = 0;
    if (i >= 0)
      {
        const auto sigma = forces.collapsed_stress(i, u, theta);
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            if (std::abs(hooke[a][b]) > 1e-6 * hooke.norm())
              worst = std::max(worst, std::abs(sigma[a][b] / hooke[a][b] - 1));
        theta_error =
          std::abs(theta[i] - trace(eps)) / std::abs(trace(eps) + 1e-300);
        log << "  " << name << ": sigma_xx = " << std::setprecision(6)
            << sigma[0][0] / 1e6 << " MPa (Hooke " << hooke[0][0] / 1e6
            << "), sigma_yy = " << sigma[1][1] / 1e6 << " (Hooke "
            << hooke[1][1] / 1e6 << "), sigma_xy = " << sigma[0][1] / 1e6
            << " (Hooke " << hooke[0][1] / 1e6 << ")" << std::endl;
        log << "    relative error sigma_xx " << std::setprecision(3)
            << std::scientific
            << (hooke[0][0] != 0 ? std::abs(sigma[0][0] / hooke[0][0] - 1) : 0.)
            << ", sigma_yy "
            << (hooke[1][1] != 0 ? std::abs(sigma[1][1] / hooke[1][1] - 1) : 0.)
            << ", sigma_xy "
            << (hooke[0][1] != 0 ? std::abs(sigma[0][1] / hooke[0][1] - 1) : 0.)
            << "; max " << worst << std::defaultfloat;
        if (trace(eps) != 0)
          log << ", |theta - tr eps|/tr eps = " << std::scientific
              << std::setprecision(1)
              << (theta_error < 1e-13 ? 0. : theta_error) << std::defaultfloat;
        log << std::endl;
      }
    return worst;
  };
  SymmetricTensor<2, dim> uniaxial, shear, isotropic;
  uniaxial[0][0]     = 1e-3;
  shear[0][1]        = 1e-3;
  isotropic          = 1e-3 * unit_symmetric_tensor<dim>();
  const double e_uni = apply(uniaxial, "uniaxial eps_xx = 1e-3");
  const double e_sh  = apply(shear, "pure shear eps_xy = 1e-3");
  const double e_iso = apply(isotropic, "isotropic eps = 1e-3 I");
  if (i >= 0)
    log << "  targets (every nonzero component): uniaxial <= 1 % "
        << (e_uni <= 0.01 ? "met" : "NOT met") << ", shear <= 2.5 % "
        << (e_sh <= 0.025 ? "met" : "NOT met") << ", isotropic round-off "
        << (e_iso <= 1e-12 ? "met" : "NOT met") << std::endl;

  // Rigid-body motion: a translation plus an infinitesimal rotation.
  std::vector<double> u(dim * solid.n_local_nodes()), theta, f;
  for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
    {
      const Tensor<1, dim> x = solid.position[k] - centre;
      u[dim * k + 0]         = 1e-3 - 1e-4 * x[1];
      u[dim * k + 1]         = -2e-3 + 1e-4 * x[0];
      if (dim == 3)
        u[dim * k + 2] = 5e-4;
    }
  forces.dilatation(u, theta);
  forces.internal_force(u, theta, f);
  double max_f = 0;
  for (const double v : f)
    max_f = std::max(max_f, std::abs(v));
  max_f = Utilities::MPI::max(max_f, MPI_COMM_WORLD);
  // Scale: the force of a uniaxial strain 1e-3 on a boundary node, about
  // E eps dx^(dim-1).
  const double scale = 210e9 * 1e-3 * std::pow(0.02, dim - 1);
  log << "  rigid-body motion: max |F|/(E 1e-3 dx^" << dim - 1
      << ") = " << (max_f / scale < 1e-12 ? 0. : max_f / scale) << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  for (const std::string correction : {"none", "partial volume"})
    {
      check<2>(log, correction);
      check<3>(log, correction);
    }
}
