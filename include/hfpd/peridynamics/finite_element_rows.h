// hfpd: the finite element rows of a hybrid solid (Zaccariotto et al. 2018,
// Ni et al. 2019). A finite element vertex's force is Q1 linear elasticity
// (plane strain or 3D) and Biot's pore force, assembled from every cell
// around it, also cells whose other vertices are PD nodes; a PD node's
// force stays the OSB one, with finite element vertices in its family at
// their own displacement. Neither side sees a ghost force under a linear
// field: the finite element row of a Q1 vertex is exact for it, and so is
// the OSB row of a node whose family members have whole families. The
// spliced tangent is not symmetric.
//
// With N_a the Q1 shape functions and lambda, mu the 3D Lame constants,
// the rows of vertex a are
//   F_ar   = -sum_cells sum_bs K_ar,bs u_bs,
//   K_ar,bs = int lambda dN_a/dx_r dN_b/dx_s + mu dN_a/dx_s dN_b/dx_r
//             + mu delta_rs grad N_a . grad N_b,
//   F^p_ar = alpha sum_cells sum_b G_ar,b p_b,  G_ar,b = int dN_a/dx_r N_b,
// which for a smooth p is -alpha grad p V_a, as the PD pore force.
#ifndef hfpd_finite_element_rows_h
#define hfpd_finite_element_rows_h

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class FiniteElementRows
  {
  public:
    /// The cells around the owned finite element vertices of @p solid
    /// (set up with mechanics, so that its halo holds their vertices).
    FiniteElementRows(const PeridynamicSolid<dim> &solid,
                      const double                 youngs_modulus,
                      const double                 poissons_ratio);

    /// Set the rows of the owned finite element vertices in @p force (dim
    /// per owned node) to their internal force under @p u (dim per local
    /// node, halo filled).
    void
    set_internal_force(const std::vector<double> &u,
                       std::vector<double>       &force) const;

    /// Add the pore force of the pressure @p p (per local node, halo
    /// filled) with Biot coefficient @p alpha to their rows.
    void
    add_pore_pressure_force(const std::vector<double> &p,
                            const double               alpha,
                            std::vector<double>       &force) const;

    /// Row i (an owned finite element vertex) of K = -dF/du: the local
    /// column nodes and their dim x dim blocks, as
    /// OsbForceState::tangent_row() returns them.
    void
    tangent_row(const std::size_t          i,
                std::vector<std::int32_t> &columns,
                std::vector<double>       &blocks,
                std::vector<std::int32_t> &slot) const;

    /// dF^p_i/dp_k (dim values per column) with Biot coefficient @p alpha,
    /// as OsbForceState::pore_pressure_row() returns it.
    void
    pore_pressure_row(const std::size_t          i,
                      const double               alpha,
                      std::vector<std::int32_t> &columns,
                      std::vector<double>       &values) const;

  private:
    static constexpr unsigned int n_vertices = 1u << dim;
    static constexpr std::int32_t no_row     = -1;

    /// The element matrices of the cells of one refinement level (all of
    /// one size on a uniform mesh): K (dim n_vertices square, row-major)
    /// and G (dim n_vertices x n_vertices).
    struct ElementMatrices
    {
      std::vector<double> stiffness, pore;
    };

    struct Cell
    {
      std::array<std::int32_t, n_vertices> node; // local node per vertex
      const ElementMatrices               *matrices;
    };

    /// Visit the cells around owned vertex i: f(cell, a), a its vertex.
    template <typename F>
    void
    for_each_cell(const std::size_t i, const F &f) const
    {
      const auto r = row_of_node[i];
      for (auto k = offsets[r]; k < offsets[r + 1]; ++k)
        f(cells[entries[k].first], entries[k].second);
    }

    std::map<unsigned int, ElementMatrices> matrices_of_level;
    std::vector<Cell>                       cells;
    /// Per owned node, its row among the finite element vertices or no_row;
    /// per row, its (cell, vertex) pairs in [offsets[r], offsets[r + 1]).
    std::vector<std::int32_t>                          row_of_node;
    std::vector<std::size_t>                           offsets;
    std::vector<std::pair<std::int32_t, unsigned int>> entries;
  };
} // namespace hfpd

#endif
