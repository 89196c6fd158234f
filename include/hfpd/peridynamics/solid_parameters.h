// hfpd: the subsections that the peridynamic solid reads: "Peridynamics"
// (the horizon and the bond quadrature) and "Solid" (failure, loads and the
// quasi-static solver).
#ifndef hfpd_peridynamics_solid_parameters_h
#define hfpd_peridynamics_solid_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  /// Which nodal pressure a broken bond's ends carry, the crack's.
  enum class BrokenBondPressure
  {
    larger_end,      // max(p_i, p_j)
    more_damaged_end // the end nearer the crack; the mean on a tie
  };

  using dealii::ParameterHandler;

  /// How a neighbour's volume enters the bond sums.
  enum class VolumeCorrection
  {
    none,
    partial_volume
  };

  struct PeridynamicParameters
  {
    double           horizon_ratio     = 3;
    VolumeCorrection volume_correction = VolumeCorrection::none;
    /// Boxes (two opposite corners each) where the solid is PD; empty: the
    /// whole box. Scene<dim> turns them into boxes and checks them.
    std::string pd_zone;
    /// How far the PD zone may grow beyond its boxes [m]: one length, or
    /// one per axis (0: it does not grow); Scene<dim> parses it. It grows
    /// around the nodes with damage or a bond stretched beyond 'PD zone
    /// growth stretch' s_c, by 'PD zone growth radius' horizons.
    std::string zone_growth_margin  = "0";
    double      zone_growth_radius  = 3;
    double      zone_growth_stretch = 0.5;
    /// Whether the growth region (and with it the fine cells) is widened
    /// during a run when the zone comes near its edge.
    bool zone_growth_remeshing = false;

    void
    add_parameters(ParameterHandler &prm);
  };

  /// The quasi-static solver of the solid.
  enum class SolidSolver
  {
    newton_amg,
    adr
  };

  /// How 'newton amg' applies the tangent in its CG.
  enum class NewtonOperator
  {
    matrix_free,
    assembled
  };

  /// The prolongators of the solid's multigrid.
  enum class MultigridAggregation
  {
    smoothed,
    plain
  };

  /// When 'newton amg' sets its multigrid up again after bonds broke.
  enum class MultigridReuse
  {
    rebuild_every_time,
    reuse_within_step,
    reuse_while_fast
  };

  /// How the pore pressure loads the skeleton.
  enum class PorePressureForce
  {
    peridynamic,
    finite_element,
    peridynamic_dilatation
  };

  struct SolidParameters
  {
    double               critical_stretch = 0; // 0: from Gc
    std::string          body_force;
    SolidSolver          solver                = SolidSolver::newton_amg;
    NewtonOperator       newton_operator       = NewtonOperator::matrix_free;
    MultigridAggregation multigrid_aggregation = MultigridAggregation::smoothed;
    MultigridReuse       multigrid_reuse = MultigridReuse::rebuild_every_time;
    double               multigrid_reuse_factor = 2;
    PorePressureForce    pore_pressure_force   = PorePressureForce::peridynamic;
    BrokenBondPressure   broken_bond_pressure  = BrokenBondPressure::larger_end;
    double               residual_tolerance    = 1e-8;
    unsigned int         max_newton_iterations = 10;
    unsigned int         max_adr_iterations    = 2000000;
    unsigned int         max_cascade_rounds    = 500;
    double               detach_damage         = 0.7;
    unsigned int         max_cg_iterations     = 2000;

    /// Whether Newton's multigrid is kept after bonds broke: the scene
    /// kinds then report its set-ups per step.
    bool
    reuses_multigrid() const
    {
      return solver == SolidSolver::newton_amg &&
             multigrid_reuse != MultigridReuse::rebuild_every_time;
    }

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
