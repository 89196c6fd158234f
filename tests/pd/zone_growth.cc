// The PD zone that grows with the crack (issue 15 point 3). A pore-pressure
// spot just outside a PD zone strains the solid there; after the solve the
// nodes whose bonds stretch beyond half of s_c call for growth, the finite
// element vertices around them become PD nodes, and the solid is solved
// again. (1) The solution equals, to the solver's tolerance, that of a
// scene whose zone is the grown one from the start; (2) the grown zone
// still passes the linear patch test (no ghost forces); (3) grown boxes
// near the edge of the growth region ask for it to widen (the refinement
// ahead of the zone); (4) a zone that would grow beyond its margin stops
// the solve with the step, the time and the place. The boxes are the same
// on 1 and 2 ranks.
#include <deal.II/base/mpi.h>

#include <hfpd/errors.h>
#include <hfpd/peridynamics/peridynamic_zone_growth.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include "../pd_setup.h"

using namespace dealii;

namespace
{
  const double E = 1e9, nu = 0.25, L = 0.96, dx = 0.02;

  std::string
  scene_text(const std::string &zone, const double margin)
  {
    std::string fixed;
    for (unsigned int s = 0; s < 4; ++s)
      fixed += " subsection " + std::string(hfpd::box_side_names[s]) +
               "\n  set Type = fixed\n end\n";
    return square_box(L, dx) +
           "subsection Material\n set Young's modulus E = 1e9\n"
           " set Poisson's ratio nu = 0.25\n set Biot coefficient alpha = 1\n"
           "end\n"
           "subsection Solid\n set Residual tolerance = 1e-12\n"
           " set Critical stretch s_c = 4e-3\nend\n"
           "subsection Solid boundary conditions\n" +
           fixed +
           "end\n"
           "subsection Peridynamics\n set PD zone = " +
           zone + "\n set PD zone growth margin = " + std::to_string(margin) +
           "\n set PD zone growth radius = 1\nend\n";
  }

  /// 10 MPa in a Gaussian spot of radius 0.04 m around @p centre.
  std::vector<double>
  spot(const hfpd::PeridynamicSolid<2> &solid, const Point<2> &centre)
  {
    std::vector<double> p(solid.n_owned_nodes());
    for (std::size_t i = 0; i < p.size(); ++i)
      p[i] = 1e7 * std::exp(-solid.position[i].distance_square(centre) /
                            (0.04 * 0.04));
    return p;
  }

  std::string
  zone_of(const std::vector<std::pair<Point<2>, Point<2>>> &boxes)
  {
    std::ostringstream s;
    s << std::setprecision(17);
    for (const auto &[low, high] : boxes)
      s << (s.tellp() > 0 ? "; " : "") << low[0] << ", " << low[1] << " : "
        << high[0] << ", " << high[1];
    return s.str();
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log  = initlog();
  const std::string                zone = "0.36, 0.36 : 0.60, 0.60";
  const Point<2>                   centre(0.63, 0.48);

  PdSetup<2>                 grows(scene_text(zone, 0.16));
  auto                      &solid = *grows.solid;
  hfpd::QuasiStaticSolver<2> qs(solid, grows.prm);
  const auto                 n_before = solid.n_global_peridynamic_nodes();
  qs.set_pore_pressure(spot(solid, centre), qs.rock_biot_coefficients());
  const auto  report = qs.solve(1, 0.);
  const auto &boxes  = qs.zone_growth()->grown_boxes();
  log << "zone " << zone << " with a 0.16 m margin: " << n_before
      << " PD nodes; after the solve " << solid.n_global_peridynamic_nodes()
      << " (" << qs.n_switched() << " switched, " << boxes.size() << " boxes), "
      << report.solves << " solves, " << report.bonds_broken << " bonds broken"
      << std::endl;
  Point<2> low = boxes.at(0).first, high = boxes.at(0).second;
  for (const auto &box : boxes)
    for (unsigned int d = 0; d < 2; ++d)
      {
        low[d]  = std::min(low[d], box.first[d]);
        high[d] = std::max(high[d], box.second[d]);
      }
  log << "grown boxes span x in [" << low[0] << ", " << high[0] << "], y in ["
      << low[1] << ", " << high[1] << "]" << std::endl;

  // (1) The same scene with the grown zone from the start.
  std::vector<std::pair<Point<2>, Point<2>>> all = grows.scene.pd_zone;
  all.insert(all.end(), boxes.begin(), boxes.end());
  PdSetup<2>                 given(scene_text(zone_of(all), 0.16));
  hfpd::QuasiStaticSolver<2> qs_given(*given.solid, given.prm);
  qs_given.set_pore_pressure(spot(*given.solid, centre),
                             qs_given.rock_biot_coefficients());
  const auto report_given = qs_given.solve(1, 0.);
  double     diff = 0, largest = 0;
  for (std::size_t k = 0; k < 2 * solid.n_owned_nodes(); ++k)
    {
      diff =
        std::max(diff,
                 std::abs(qs.displacement()[k] - qs_given.displacement()[k]));
      largest = std::max(largest, std::abs(qs_given.displacement()[k]));
    }
  diff    = Utilities::MPI::max(diff, MPI_COMM_WORLD);
  largest = Utilities::MPI::max(largest, MPI_COMM_WORLD);
  log << "zone given grown: " << given.solid->n_global_peridynamic_nodes()
      << " PD nodes, " << report_given.solves << " solve(s), "
      << qs_given.n_switched()
      << " switched; max |u_grown - u_given|/max |u| = "
      << (diff / largest < 1e-9 ? "below 1e-9 (met)" : "NOT met") << std::endl;

  // (2) The linear patch test on the grown zone.
  const hfpd::OsbForceState<2> forces(solid, E, nu);
  std::vector<double>          u(2 * solid.n_local_nodes()), theta, f;
  for (std::size_t k = 0; k < solid.n_local_nodes(); ++k)
    {
      const auto &x = solid.position[k];
      u[2 * k]      = 1e-3 * x[0] + 4e-4 * x[1];
      u[2 * k + 1]  = -2e-4 * x[0] + 5e-4 * x[1];
    }
  forces.dilatation(u, theta);
  forces.internal_force(u, theta, f);
  double worst = 0;
  for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
    {
      const auto &x = solid.position[i];
      if (x[0] < 1e-9 || x[0] > L - 1e-9 || x[1] < 1e-9 || x[1] > L - 1e-9)
        continue;
      for (unsigned int d = 0; d < 2; ++d)
        worst = std::max(worst, std::abs(f[2 * i + d]) / (E * 1e-3 * dx));
    }
  worst = Utilities::MPI::max(worst, MPI_COMM_WORLD);
  log << "grown zone, linear field: max |F|/(E 1e-3 dx) off the boundary = "
      << (worst < 1e-9 ? "round-off (met)" : "NOT met") << std::endl;

  // (3) Grown boxes within half the margin (0.08 m) of the growth region's
  // edge (x = 0.76) ask for it to widen by their bounding box and the
  // margin (its refinement ahead of the zone).
  if (const auto box = qs.zone_growth()->region_extension())
    log << "grown boxes near the region's edge: widen it by [" << box->first
        << "] - [" << box->second << "]" << std::endl;
  else
    log << "grown boxes near the region's edge: no widening (NOT met)"
        << std::endl;

  // (4) A margin too narrow for the growth.
  PdSetup<2>                 narrow(scene_text(zone, 0.04));
  hfpd::QuasiStaticSolver<2> qs_narrow(*narrow.solid, narrow.prm);
  qs_narrow.set_pore_pressure(spot(*narrow.solid, centre),
                              qs_narrow.rock_biot_coefficients());
  try
    {
      qs_narrow.solve(7, 0.5);
      log << "0.04 m margin: no error (NOT met)" << std::endl;
    }
  catch (const hfpd::NumericalError &e)
    {
      log << "0.04 m margin: " << e.what() << std::endl;
    }
}
