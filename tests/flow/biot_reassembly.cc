// Q^T is reassembled only when a cell's Biot coefficient changes, and the
// decision is collective. The fracture zone is put into one corner of the
// box, which on two ranks lies in the cells of one rank and outside the
// other's ghost layer: a rank-local decision left one rank out of the
// collective compress() and aborted a 2-rank Ex. 5 run. Printed: the
// Frobenius norm of Q^T after each assembly against the first one (all
// reservoir), and Q^T du for a uniform expansion u = eps (x, y), whose
// rows sum to eps * dim * (area of the cells with alpha != 0) * alpha,
// with the paper's zero coefficient in the fracture zone ('Crack volume
// coupling = none (paper)'; with 'opening' it is 1 there, a change too).
// Last, the content accounted at u = du with the corner's coefficients,
// then all reservoir again: the content jump Q_new^T u - m sums to
// 2 eps alpha times the area whose alpha changed, the corner's 0.16 -
// 0.156833 m^2.
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <hfpd/flow/biot_coupling_matrix.h>

#include "../flow_setup.h"
#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  const hfpd::Parameters          &prm = parameters_from(
    "subsection Geometry\n set Upper right corner = 0.4, 0.4\n"
             " set Grid spacing dx = 0.02\nend\n"
             "subsection Material\n set Biot coefficient alpha = 0.8\nend\n"
             "subsection Fracture flow\n"
             " set Crack volume coupling = none (paper)\nend\n");
  FlowSetup                   setup(prm);
  const auto                 &dofs = setup.flow.dof_handler();
  hfpd::BiotCouplingMatrix<2> biot(dofs);

  std::map<types::global_dof_index, Point<2>> points;
  DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dofs, points);
  const IndexSet relevant = DoFTools::extract_locally_relevant_dofs(dofs);
  TrilinosWrappers::MPI::Vector du(biot.displacement_dofs(), MPI_COMM_WORLD),
    change(dofs.locally_owned_dofs(), MPI_COMM_WORLD);
  const double eps = 1e-3;
  for (const auto g : dofs.locally_owned_dofs())
    for (unsigned int d = 0; d < 2; ++d)
      du[2 * g + d] = eps * points.at(g)[d];
  du.compress(VectorOperation::insert);

  double     first  = 0;
  const auto report = [&](const std::string &what) {
    const double norm = biot.transpose().frobenius_norm();
    if (first == 0)
      first = norm;
    biot.volume_change(du, change);
    // Each row of Q^T du is int N_i alpha div u over the cells around
    // node i; their sum is the integral of alpha div u = 2 eps alpha.
    log << what << ": |Q^T|_F / first = " << norm / first
        << ", sum(Q^T du)/(2 eps alpha) = "
        << change.mean_value() * change.size() / (2 * eps * 0.8) << " m^2"
        << std::endl;
  };
  biot.assemble(setup.coupling);
  report("all reservoir");

  // Damage 1 at the nodes with x, y <= 0.04: the cells of that corner
  // become fracture zone (alpha = 0) or transition.
  TrilinosWrappers::MPI::Vector owned_damage(dofs.locally_owned_dofs(),
                                             MPI_COMM_WORLD),
    damage(dofs.locally_owned_dofs(), relevant, MPI_COMM_WORLD);
  for (const auto g : dofs.locally_owned_dofs())
    owned_damage[g] =
      (points.at(g)[0] <= 0.04 + 1e-12 && points.at(g)[1] <= 0.04 + 1e-12) ?
        1. :
        0.;
  owned_damage.compress(VectorOperation::insert);
  damage = owned_damage;
  setup.coupling.update(dofs, &damage);
  biot.assemble(setup.coupling);
  report("fracture zone in one corner");

  biot.assemble(setup.coupling);
  report("the same properties again");

  TrilinosWrappers::MPI::Vector jump(change);
  biot.content_jump(du, jump); // the first: accounts m = Q^T u, no jump
  log << "the first content_jump(): |jump| = " << jump.l2_norm() << std::endl;
  owned_damage = 0;
  damage       = owned_damage;
  setup.coupling.update(dofs, &damage);
  biot.assemble(setup.coupling);
  biot.content_jump(du, jump);
  report("reassembled, all reservoir again");
  log << "  content jump: sum(Q_new^T u - m)/(2 eps alpha) = "
      << jump.mean_value() * jump.size() / (2 * eps * 0.8) << " m^2"
      << std::endl;
}
