// The cells a crack cuts ('Crack volume coupling = cut cells'): on
// hand-made vertex masks of one cell (a broken edge, a broken body
// diagonal, a broken bond to a node outside the cell), and in a 0.4 m cube
// (dx = 0.02) with a disc crack of radius 0.15 m half a cell above the node
// layer z = 0.2: every cut cell lies in the one layer the disc passes
// through, the cut cells' area against the disc's pi a^2, and the Biot
// coefficients the coupling gives them (1) and every other cell (the
// rock's alpha_r = 0.6, whatever its zone).
#include <deal.II/dofs/dof_tools.h>

#include <hfpd/coupling/crack_cut_cells.h>
#include <hfpd/coupling/damage_permeability_coupling.h>

#include "../pd_setup.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  // Bit sum_c (d_c + 1) 3^c of the lattice offset d.
  const auto bit = [](const int dx, const int dy, const int dz) {
    return double(1u << ((dx + 1) + 3 * (dy + 1) + 9 * (dz + 1)));
  };
  std::vector<double> masks(8, 0.);
  log << "no broken bond: cut " << hfpd::cell_is_cut<3>(masks) << std::endl;
  masks[0] = bit(0, 0, 1); // vertex 0 to vertex 4, the edge along z
  log << "edge 0-4 broken: cut " << hfpd::cell_is_cut<3>(masks) << std::endl;
  masks[0] = bit(-1, 0, 0); // to a node left of the cell
  log << "bond from vertex 0 to the left broken: cut "
      << hfpd::cell_is_cut<3>(masks) << std::endl;
  masks[0] = 0;
  masks[7] = bit(-1, -1, -1); // vertex 7 to vertex 0, the body diagonal
  log << "body diagonal 7-0 broken: cut " << hfpd::cell_is_cut<3>(masks)
      << std::endl;

  const std::string prm = "set Dimension = 3\nsubsection Geometry\n"
                          " set Lower left corner = 0, 0, 0\n"
                          " set Upper right corner = 0.4, 0.4, 0.4\n"
                          " set Grid spacing dx = 0.02\nend\n"
                          "subsection Cracks\n set Initial planar cracks = "
                          "disc: 0.2, 0.2, 0.21 : 0, 0, 1 : 0.15\nend\n"
                          "subsection Material\n set Biot coefficient alpha "
                          "= 0.6\nend\nsubsection Fracture flow\n set Crack "
                          "volume coupling = cut cells\nend\n";
  PdSetup<3>        setup(prm);
  const IndexSet    owned = setup.dofs.locally_owned_dofs();
  IndexSet          relevant;
  DoFTools::extract_locally_relevant_dofs(setup.dofs, relevant);
  TrilinosWrappers::MPI::Vector owned_masks(owned, MPI_COMM_WORLD),
    node_masks(owned, relevant, MPI_COMM_WORLD),
    node_damage(owned, relevant, MPI_COMM_WORLD);
  hfpd::compute_broken_neighbour_masks(*setup.solid, 0.02, owned_masks);
  owned_masks.compress(VectorOperation::insert);
  node_masks = owned_masks;
  setup.solid->copy_damage_to(owned_masks);
  owned_masks.compress(VectorOperation::insert);
  node_damage = owned_masks;

  hfpd::DamagePermeabilityCoupling<3> coupling(setup.prm);
  coupling.update(setup.dofs, &node_damage, nullptr, &node_masks);
  double n_cut = 0, outside_layer = 0, wrong_alpha = 0, transition = 0,
         wrong_flow = 0;
  for (const auto &cell : setup.dofs.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        const auto &e   = coupling[cell->active_cell_index()];
        const bool  cut = e.crack_share == 1.;
        n_cut += cut;
        outside_layer += cut && std::abs(cell->center()[2] - 0.21) > 1e-9;
        wrong_alpha += e.biot != (cut ? 1. : 0.6);
        transition += !cut && e.zone != hfpd::Zone::reservoir;
        // A cut cell conducts and stores as a crack of its aperture, so
        // that the fluid can reach the volume its alpha = 1 counts.
        const double h = cell->minimum_vertex_distance();
        wrong_flow +=
          cut &&
          (e.permeability != coupling.fracture_permeability(e.aperture, h) ||
           e.storage != coupling.fracture_storage(e.aperture, h));
      }
  n_cut             = Utilities::MPI::sum(n_cut, MPI_COMM_WORLD);
  outside_layer     = Utilities::MPI::sum(outside_layer, MPI_COMM_WORLD);
  wrong_alpha       = Utilities::MPI::sum(wrong_alpha, MPI_COMM_WORLD);
  transition        = Utilities::MPI::sum(transition, MPI_COMM_WORLD);
  wrong_flow        = Utilities::MPI::sum(wrong_flow, MPI_COMM_WORLD);
  const double area = n_cut * 0.02 * 0.02, disc = numbers::PI * 0.15 * 0.15;
  log << "disc of radius 0.15 at z = 0.21: " << n_cut << " cut cells, "
      << outside_layer << " outside the layer 0.2 < z < 0.22" << std::endl
      << "  their area / (pi a^2) = " << std::setprecision(4) << area / disc
      << std::endl
      << "  cells whose alpha is not 1 (cut) or alpha_r = 0.6: " << wrong_alpha
      << std::endl
      << "  damaged cells (transition or fracture zone) not cut, at alpha_r: "
      << transition << std::endl
      << "  cut cells without the crack's permeability and storage: "
      << wrong_flow << std::endl;
  return 0;
}
