// hfpd: the FE coupling matrix Q of Eq. 3.1.2, as its transpose Q^T (rows
// the pressure DoFs g, columns the displacement DoFs dim g + d of the Q1
// vector field with interleaved components; PD node = Q1 vertex).
//
// Sign convention (erratum E10): the fluid balance reads
//   S dp/dt + Q^T du/dt + H p = f,   (Q^T u)_i = int alpha N_i div u,
// so an expanding skeleton (div du > 0) lowers the pressure and injection
// (f > 0) raises it. In a cell the crack runs through, int div du over the
// cell is the crack's opening volume there (plus the rock's own strain), so
// with the fracture zone's alpha = 1 the crack takes up fluid as it opens.
// The paper drops the term there instead (after Eq. 3.1.9), selectable as
// 'Fracture flow/Crack volume coupling = none (paper)'.
#ifndef hfpd_biot_coupling_matrix_h
#define hfpd_biot_coupling_matrix_h

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/linear_algebra/hanging_node_condensation.h>

#include <functional>
#include <memory>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class BiotCouplingMatrix
  {
  public:
    /// @p pressure_dofs: the scalar Q1 DoFHandler of the flow (and of the
    /// PD nodes).
    explicit BiotCouplingMatrix(const DoFHandler<dim> &pressure_dofs);

    /// The Biot coefficient of the volumetric term of an element: the
    /// zone's (DamagePermeabilityCoupling: alpha_r, interpolated, 1 in the
    /// fracture zone or 0 there with 'Crack volume coupling = none').
    static double
    biot_coefficient(const ElementProperties &element);

    /// (Re)compute Q^T from the element properties of @p coupling (owned
    /// and ghost cells must be up to date). Each rank assembles its owned
    /// rows from all cells around them, so no entries travel. Q depends on
    /// the properties through the cells' Biot coefficients alone: when none
    /// changed (the fluid-driven scene updates the properties every step,
    /// the zones seldom), nothing is done.
    void
    assemble(const DamagePermeabilityCoupling<dim> &coupling);

    /// The skeleton's whole fluid content ('Crack volume coupling = cut
    /// cells'): alpha times the whole volume change, m = Q^T u, so that a
    /// cell whose alpha rises to 1 as a crack cuts it takes up the opening
    /// it had before (the elastic opening ahead of the tip) as well as the
    /// opening to come; the incremental alpha_new Q^T du alone lost that,
    /// 0.3 of the injected volume on prm/penny_injection.prm. The content
    /// the flow has accounted, m, is kept: a step's volume change is
    /// Q^T du + the jump Q^T u_a - m, u_a the whole displacement m was
    /// accounted at (u^n; u^{n-1} where the flow lags the solid), and the
    /// jump is zero unless the coefficients changed since; add_content()
    /// then adds the step's volume change to m.
    ///
    /// Whether there is an m (false at the first step and on a new mesh).
    bool
    has_content() const
    {
      return content.size() > 0;
    }

    /// The jump at @p u_a (the whole displacement, laid out as du) into
    /// @p jump; without an m yet, m = Q^T @p u_a and the jump is zero.
    /// Needed only where has_content() is false or the coefficients
    /// changed: the jump is zero otherwise.
    void
    content_jump(const TrilinosWrappers::MPI::Vector &u_a,
                 TrilinosWrappers::MPI::Vector       &jump);

    /// m += @p volume_change, the step's whole volume change (its jump
    /// included).
    void
    add_content(const TrilinosWrappers::MPI::Vector &volume_change)
    {
      content += volume_change;
    }

    /// The accounted content, for checkpoints: per owned pressure DoF,
    /// empty before the first content_jump(); reinit it to the owned
    /// pressure DoFs before loading into it.
    TrilinosWrappers::MPI::Vector &
    accounted_content()
    {
      return content;
    }

    /// One owned node's rows for assemble_from_rows().
    struct NodeRows
    {
      /// Row g of Q^T: displacement DoFs and their entries.
      std::vector<types::global_dof_index> u_columns;
      std::vector<double>                  qt_values;
      /// Rows dim g + d of Q: pressure DoFs, dim entries per column.
      std::vector<types::global_dof_index> p_columns;
      std::vector<double>                  q_values;
    };

    /// Q^T and Q from the rows that @p rows fills for each owned pressure
    /// DoF g, in place of the Q1 volume (the 'peridynamic dilatation'
    /// coupling); the caller makes the two each other's transpose, and
    /// does not call assemble() as well.
    void
    assemble_from_rows(
      const std::function<void(types::global_dof_index, NodeRows &)> &rows);

    /// Q^T: owned pressure rows, displacement columns.
    const TrilinosWrappers::SparseMatrix &
    transpose() const
    {
      return matrix_qt;
    }

    /// Q itself: owned displacement rows, pressure columns. Q p is the
    /// pore-pressure force of the 'finite element' kind: (Q p)_{g,d} =
    /// int alpha p dN_g/dx_d, that is -int alpha N_g dp/dx_d inside the
    /// domain.
    const TrilinosWrappers::SparseMatrix &
    matrix() const
    {
      return matrix_q;
    }

    /// The displacement DoFs dim g + d of the owned nodes g.
    const IndexSet &
    displacement_dofs() const
    {
      return owned_displacement;
    }

    /// @p volume_change = Q^T @p du: per pressure DoF, the fluid volume the
    /// skeleton's deformation @p du takes up, int alpha N_i div du. On a
    /// graded mesh @p du is conforming (its hanging entries interpolated)
    /// and the rows are condensed, P^T Q^T du, with zero hanging rows.
    void
    volume_change(const TrilinosWrappers::MPI::Vector &du,
                  TrilinosWrappers::MPI::Vector       &volume_change) const;

  private:
    const DoFHandler<dim>         &dofs;
    IndexSet                       owned_displacement;
    TrilinosWrappers::SparseMatrix matrix_qt, matrix_q;
    bool                           has_pattern = false;
    /// The hanging-node rows of a graded mesh (null on a uniform one).
    std::unique_ptr<HangingNodeCondensation> hanging_rows;
    // Per active cell: the Biot coefficient Q was last assembled with, and
    // the element matrix without it (computed once: building FEValues for
    // every cell at every step was 16 % of Ex. 5's run time).
    std::vector<double>             assembled_alpha;
    std::vector<FullMatrix<double>> unit_matrices;
    /// The accounted content m.
    TrilinosWrappers::MPI::Vector content;
  };
} // namespace hfpd

#endif
