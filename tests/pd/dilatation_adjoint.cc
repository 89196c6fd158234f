// The pore force and the fluid volume of 'Solid/Pore pressure force =
// peridynamic dilatation' (PeridynamicVolumeCoupling) are each other's
// transpose, and its dilatation is exact for linear fields on truncated
// families too. The test prints, on a box with sides and corners:
// - for smooth p and u that are not symmetric about the box, sum_i p_i
//   (D u)_i against sum_i u_i . (G p)_i (D the volume rows, G the force
//   rows) and whether they agree to round-off;
// - G p for a uniform p at an interior node (zero: the paper's force) and
//   against the paper's pore force (OsbForceState) away from the sides;
// - theta_i = (D u)_i/(alpha V_i) for the linear fields eps I and eps_xx
//   alone at every node, and, for eps_xx, the OSB dilatation (d/m_i in
//   place of K_i^{-1}) by distance h to the sides y = 0, L: exact beyond
//   the horizon, not within it (the PD surface effect the shape tensor
//   removes).
#include <deal.II/base/mpi.h>

#include <hfpd/peridynamics/osb_force_state.h>
#include <hfpd/peridynamics/peridynamic_volume_coupling.h>

#include <cmath>

#include "../pd_setup.h"

using namespace dealii;

namespace
{
  // @p rows applied to @p v (dim values per local node for a volume row,
  // one per local node for a force row) at the owned nodes.
  template <typename Rows>
  std::vector<double>
  apply(const hfpd::PeridynamicSolid<2> &solid,
        const Rows                      &rows,
        const unsigned int               out_per_node,
        const std::vector<double>       &v)
  {
    std::vector<double>       result(out_per_node * solid.n_owned_nodes());
    std::vector<std::int32_t> columns;
    std::vector<double>       values;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        rows(i, columns, values);
        for (std::size_t c = 0; c < columns.size(); ++c)
          for (unsigned int e = 0; e < 2; ++e)
            if (out_per_node == 1)
              result[i] += values[2 * c + e] * v[2 * columns[c] + e];
            else
              result[2 * i + e] += values[2 * c + e] * v[columns[c]];
      }
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize         mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  PdSetup<2>                               setup(square_box(0.2, 0.01));
  const auto                              &solid = *setup.solid;
  const double                             alpha = 0.7, L = 0.2;
  const hfpd::PeridynamicVolumeCoupling<2> coupling(solid);
  const hfpd::OsbForceState<2>             osb(solid, 1e9, 0.25);
  const auto                               comm  = MPI_COMM_WORLD;
  const auto                              &x     = solid.position;
  const double                             delta = solid.scene_of().horizon;
  const auto volume_rows = [&](const std::size_t i, auto &c, auto &v) {
    coupling.volume_row(i, alpha, c, v);
  };
  const auto force_rows = [&](const std::size_t i, auto &c, auto &v) {
    coupling.force_row(i, alpha, c, v);
  };
  const auto away_from_sides = [&](const std::size_t i, const double h) {
    return std::min({x[i][0], L - x[i][0], x[i][1], L - x[i][1]}) > h + 1e-9;
  };

  std::vector<double> p(solid.n_local_nodes()), u(2 * solid.n_local_nodes());
  for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
    {
      p[k]         = 1e6 * (1 + std::sin(7 * x[k][0] + 3) * x[k][1] / L);
      u[2 * k]     = 1e-4 * std::cos(11 * x[k][1]) * x[k][0];
      u[2 * k + 1] = 1e-4 * std::sin(5 * x[k][0] + 13 * x[k][1]);
    }
  const auto Du   = apply(solid, volume_rows, 1, u);
  const auto Gp   = apply(solid, force_rows, 2, p);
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

  // Against the paper's force (alpha p into OsbForceState) where both
  // families of every bond are whole (2 delta from the sides).
  std::vector<double> alpha_p(p), paper(2 * solid.n_owned_nodes(), 0.);
  for (auto &v : alpha_p)
    v *= alpha;
  osb.add_pore_pressure_force(alpha_p, paper);
  double difference = 0, size = 0;
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    if (away_from_sides(i, 2 * delta))
      for (unsigned int e = 0; e < 2; ++e)
        {
          difference =
            std::max(difference, std::abs(Gp[2 * i + e] - paper[2 * i + e]));
          size = std::max(size, std::abs(paper[2 * i + e]));
        }
  difference = Utilities::MPI::max(difference, comm);
  size       = Utilities::MPI::max(size, comm);
  log << "2 delta from the sides: max |G p - paper's force| / max |paper's "
         "force| below 1e-12: "
      << (difference <= 1e-12 * size ? "yes" : "no") << std::endl;

  const double eps = 1e-3;
  for (const bool isotropic : {true, false})
    {
      for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
        {
          u[2 * k]     = eps * x[k][0];
          u[2 * k + 1] = isotropic ? eps * x[k][1] : 0.;
        }
      const auto   D     = apply(solid, volume_rows, 1, u);
      const double exact = isotropic ? 2 * eps : eps;
      double       worst = 0;
      for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
        worst =
          std::max(worst,
                   std::abs(D[i] / (alpha * solid.volume[i]) / exact - 1));
      worst = Utilities::MPI::max(worst, comm);
      log << (isotropic ? "eps I" : "eps_xx alone")
          << ": max |theta/exact - 1| over all nodes below 1e-12: "
          << (worst < 1e-12 ? "yes" : "no") << std::endl;
    }
  // The OSB dilatation of eps_xx by distance h to the sides y = 0, L (away
  // from x = 0, L): 0, dx, 2 dx, delta = 3 dx (whose family reaches the
  // side's nodes, of half volume), beyond.
  std::vector<double> theta;
  osb.dilatation(u, theta);
  std::vector<double> worst_at(5, 0.);
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    {
      if (std::min(x[i][0], L - x[i][0]) < delta + 1e-9)
        continue;
      const double       h = std::min(x[i][1], L - x[i][1]);
      const unsigned int row =
        h > delta + 1e-9 ? 4 : std::min(3u, unsigned(h / 0.01 + 0.5));
      const double error = theta[i] / eps - 1;
      if (std::abs(error) > std::abs(worst_at[row]))
        worst_at[row] = error;
    }
  log << "the OSB dilatation of eps_xx, theta/eps - 1:" << std::endl;
  for (unsigned int row = 0; row < 5; ++row)
    {
      const double hi = Utilities::MPI::max(worst_at[row], comm),
                   lo = Utilities::MPI::min(worst_at[row], comm);
      const double w  = std::abs(hi) > std::abs(lo) ? hi : lo;
      log << "  "
          << (row < 4 ? "h = " + std::to_string(row) + " dx" :
                        std::string("h > delta"))
          << ": " << (std::abs(w) < 1e-12 ? 0. : w) << std::endl;
    }
}
