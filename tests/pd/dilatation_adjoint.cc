// The PD pore-pressure force is the work-conjugate of the PD dilatation
// ('Solid/Pore pressure force = peridynamic dilatation', doc/theory.md
// section 7): for any p and u, sum_i p_i (D u)_i = sum_i u_i . (G p)_i with
// D the rows OsbForceState::dilatation_row() (alpha V_i theta_i) and G p the
// force of add_pore_pressure_force(), on the truncated families of a box's
// sides and corners too. The test prints both sums for smooth fields that
// are not symmetric about the box, their relative difference (round-off),
// and the dilatation theta_i = (D u)_i/(alpha V_i) of two uniform strains:
// an isotropic one (exact, 2 eps, at every node) and eps_xx alone, exact
// (eps) beyond the horizon of the sides y = 0, L but not within it, where
// the truncated families see more of the strain along the side (the PD
// surface effect, which the fluid row then sees as well).
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_force_state.h>

#include <cmath>

#include "../pd_setup.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  PdSetup<2>                       setup(square_box(0.2, 0.01));
  const auto                      &solid = *setup.solid;
  const double                     alpha = 0.7, L = 0.2;
  hfpd::OsbForceState<2>           forces(solid, 1e9, 0.25);
  const auto                       coefficients =
    hfpd::OsbForceState<2>::BiotCoefficients::rock(alpha);
  const auto  comm = MPI_COMM_WORLD;
  const auto &x    = solid.position;

  // D u at the owned nodes.
  const auto dilatation = [&](const std::vector<double> &u) {
    std::vector<double>       Du(solid.n_owned_nodes(), 0.);
    std::vector<std::int32_t> columns;
    std::vector<double>       values;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        forces.dilatation_row(i, alpha, columns, values);
        for (std::size_t c = 0; c < columns.size(); ++c)
          for (unsigned int e = 0; e < 2; ++e)
            Du[i] += values[2 * c + e] * u[2 * columns[c] + e];
      }
    return Du;
  };

  std::vector<double> p(solid.n_local_nodes()), u(2 * solid.n_local_nodes());
  for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
    {
      p[k]         = 1e6 * (1 + std::sin(7 * x[k][0] + 3) * x[k][1] / L);
      u[2 * k]     = 1e-4 * std::cos(11 * x[k][1]) * x[k][0];
      u[2 * k + 1] = 1e-4 * std::sin(5 * x[k][0] + 13 * x[k][1]);
    }
  std::vector<double> Gp(2 * solid.n_owned_nodes(), 0.);
  forces.add_pore_pressure_force(p, Gp, coefficients);
  const auto Du   = dilatation(u);
  double     p_Du = 0, u_Gp = 0;
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    {
      p_Du += p[i] * Du[i];
      u_Gp += u[2 * i] * Gp[2 * i] + u[2 * i + 1] * Gp[2 * i + 1];
    }
  p_Du = Utilities::MPI::sum(p_Du, comm);
  u_Gp = Utilities::MPI::sum(u_Gp, comm);
  log << "p . D u = " << p_Du << ", u . G p = " << u_Gp
      << ", relative difference below 1e-12: "
      << (std::abs(p_Du - u_Gp) <= 1e-12 * std::abs(p_Du) ? "yes" : "no")
      << std::endl;

  const double eps = 1e-3, delta = solid.scene_of().horizon;
  for (const bool isotropic : {true, false})
    {
      for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
        {
          u[2 * k]     = eps * x[k][0];
          u[2 * k + 1] = isotropic ? eps * x[k][1] : 0.;
        }
      const auto   D     = dilatation(u);
      const double exact = isotropic ? 2 * eps : eps;
      // By distance h to the sides y = 0, L: 0, dx, 2 dx, delta = 3 dx (its
      // family reaches the side's nodes, of half volume), beyond.
      std::vector<double> worst_at(5, 0.);
      double              worst_any = 0;
      for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
        {
          const double theta = D[i] / (alpha * solid.volume[i]);
          const double error = theta / exact - 1;
          worst_any          = std::max(worst_any, std::abs(error));
          // Distance to the sides y = 0, L, away from the sides x = 0, L.
          const double h = std::min(x[i][1], L - x[i][1]);
          if (std::min(x[i][0], L - x[i][0]) < delta + 1e-9)
            continue;
          const unsigned int row =
            h > delta + 1e-9 ? 4 : std::min(3u, unsigned(h / 0.01 + 0.5));
          if (std::abs(error) > std::abs(worst_at[row]))
            worst_at[row] = error;
        }
      worst_any = Utilities::MPI::max(worst_any, comm);
      log << (isotropic ? "isotropic eps I" : "eps_xx alone")
          << ": max |theta/exact - 1| over all nodes = "
          << (worst_any < 1e-12 ? 0. : worst_any) << std::endl;
      if (!isotropic)
        for (unsigned int row = 0; row < 5; ++row)
          {
            const double hi = Utilities::MPI::max(worst_at[row], comm),
                         lo = Utilities::MPI::min(worst_at[row], comm);
            const double w  = std::abs(hi) > std::abs(lo) ? hi : lo;
            log << "  "
                << (row < 4 ? "h = " + std::to_string(row) + " dx" :
                              std::string("h > delta"))
                << ": theta/eps - 1 = " << (std::abs(w) < 1e-12 ? 0. : w)
                << std::endl;
          }
    }
}
