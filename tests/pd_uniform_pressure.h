// hfpd tests: the solid's displacement under a uniform pore pressure, which
// a solid with its sides fixed must not move under (the patch tests).
#ifndef hfpd_tests_pd_uniform_pressure_h
#define hfpd_tests_pd_uniform_pressure_h

#include <hfpd/peridynamics/quasi_static_solver.h>

#include "pd_setup.h"

/// max |u| over all ranks after a solve under the pore pressure @p p at
/// every node (the rock's Biot coefficient), bonds kept.
template <int dim>
double
max_displacement_under_uniform_pressure(PdSetup<dim> &setup, const double p)
{
  auto                        &solid = *setup.solid;
  hfpd::QuasiStaticSolver<dim> qs(solid, setup.prm);
  qs.set_pore_pressure(std::vector<double>(solid.n_owned_nodes(), p));
  qs.solve_without_breaking(0, 0.);
  double worst = 0;
  for (const double v : qs.displacement())
    worst = std::max(worst, std::abs(v));
  return dealii::Utilities::MPI::max(worst, MPI_COMM_WORLD);
}

#endif
