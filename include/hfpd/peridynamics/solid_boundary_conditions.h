// hfpd: the solid's boundary conditions at the PD nodes: which displacement
// components are prescribed (and to what), and the nodal forces of
// tractions.
#ifndef hfpd_solid_boundary_conditions_h
#define hfpd_solid_boundary_conditions_h

#include <hfpd/peridynamics/peridynamic_solid.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// 'fixed', 'roller' and 'displacement' sides prescribe components on
  /// every node within 'Layer thickness' of the side (the boundary nodes
  /// when 0). A node on several sides gets every condition; where two sides
  /// prescribe one component, the later side (Left, Right, Bottom, Top,
  /// Front, Back) wins. A 'traction' side loads its boundary nodes with
  /// F_i = T(x_i, t) A_i, A_i the node's share of the side (dx per node in
  /// 2D, half of it at the side's ends), so that sum F_i = int T dA.
  template <int dim>
  class SolidBoundaryConditions
  {
  public:
    SolidBoundaryConditions(const PeridynamicSolid<dim> &solid);

    /// Prescribed values and traction forces at time @p t.
    void
    update(const double t);

    /// Per local node and component (dim i + d): prescribed or not.
    std::vector<bool> constrained;
    /// Prescribed value where constrained (local nodes).
    std::vector<double> value;
    /// Traction forces on the owned nodes (dim per node).
    std::vector<double> traction_force;
    /// Whether any side is a 'traction' side.
    bool has_traction = false;

  private:
    /// Whether local node i lies on side s (within @p distance).
    bool
    on_side(const std::size_t  i,
            const unsigned int s,
            const double       distance) const;

    const PeridynamicSolid<dim> &solid;
    const Scene<dim>            &scene;
  };
} // namespace hfpd

#endif
