// hfpd: the cells a crack cuts, from the bonds between their own vertices.
//
// The crack's opening volume enters the fluid's balance through the
// volumetric term of the cells it runs through: int div du over a cell is
// the flux of du through its faces, so over one layer of cells that
// straddles the crack it is the opening integrated over the crack's area
// (plus the layer's own small strain). The damage zones do not give that
// layer: in 3D a planar crack's node damage reaches 0.38 only, so the
// fracture zone (c2 = 0.35) stops short of the crack's edge, and the
// transition zone's cells beside the crack add the compression of the rock
// along its faces. A cell is cut where a bond between two of its own
// vertices (its edges and diagonals, all within a horizon of m >= 2) is
// broken: exactly the layer the crack's faces bound.
//
// Each owned node stores which of its 3^dim - 1 lattice neighbours' bonds
// are broken, as the bits of an integer held in a Q1 vector (26 bits in
// 3D, exact in a double), ghosted like the damage, so that every rank
// decides its cells from its own and its ghost vertices.
#ifndef hfpd_crack_cut_cells_h
#define hfpd_crack_cut_cells_h

#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// For every owned node of @p solid, the bits of its broken bonds to its
  /// lattice neighbours (spacing @p dx: offsets d dx with d in {-1, 0,
  /// 1}^dim, bit sum_c (d_c + 1) 3^c) into the owned entries of the Q1
  /// vector @p node_masks (the caller compresses and ghosts it). Bonds
  /// through holes count: a hole's fluid is not rock either.
  template <int dim>
  void
  compute_broken_neighbour_masks(const PeridynamicSolid<dim>   &solid,
                                 const double                   dx,
                                 TrilinosWrappers::MPI::Vector &node_masks);

  /// Whether a cell whose vertices (in deal.II's order: bit c of the
  /// vertex number is its offset along axis c) carry @p vertex_masks has a
  /// broken bond between two of them.
  template <int dim>
  bool
  cell_is_cut(const std::vector<double> &vertex_masks);
} // namespace hfpd

#endif
