#include <hfpd/peridynamics/solid_parameters.h>
#include <hfpd/selection_parameter.h>

namespace hfpd
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void
  PeridynamicParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Peridynamics");
    prm.add_parameter("Horizon ratio m",
                      horizon_ratio,
                      "m-ratio delta/dx: the horizon delta = m dx. Families "
                      "hold every node within delta (28 neighbours at m = 3 "
                      "in 2D).",
                      Double(1.0, 10.0));
    add_selection(
      prm,
      "Volume correction",
      volume_correction,
      "How a neighbour's volume enters the bond sums. none: the whole "
      "volume V_j of every node within delta (the paper's quadrature). "
      "partial volume: V_j times the fraction of the node's cell (the "
      "dx-box centred on it) that lies inside the horizon ball, so that "
      "families reach delta + sqrt(dim) dx/2. At "
      "m = 3 it lowers the patch-test errors from 0.4-1.6 % to 0.2-0.8 % in "
      "2D and from 5-8 % to 0.02 % in 3D, for 1.6x (2D) and 2.1x (3D) the "
      "bonds (doc/verification.md).",
      SelectionNames<VolumeCorrection>{{VolumeCorrection::none, "none"},
                                       {VolumeCorrection::partial_volume,
                                        "partial volume"}});
    prm.add_parameter(
      "PD zone",
      pd_zone,
      "Where the solid is peridynamic: boxes given by two opposite corners, "
      "'x1, y1 : x2, y2' (three coordinates each in 3D), separated by ';'. "
      "The Q1 vertices inside a box are PD nodes (OSB forces from their "
      "whole families, whose bonds may break), the others finite element "
      "vertices (Q1 linear elasticity, assembled from every cell around "
      "them; their bonds never break), spliced as in Zaccariotto et al. "
      "2018: a linear field gives no ghost forces (doc/theory.md section "
      "9). Each box must hold every initial and natural crack it meets with "
      "a horizon to spare, and be at least 2 delta wide. Empty: PD in the "
      "whole box.",
      Anything());
    prm.add_parameter(
      "PD zone growth margin",
      zone_growth_margin,
      "How far the PD zone may grow beyond its boxes [m]: one length for "
      "every axis, or one per axis ('mx, my' in 2D, 'mx, my, mz' in 3D), "
      "so that a crack that runs along x needs no margin across it; 0: "
      "it stays as given. With a margin, the cells of size dx cover the "
      "boxes widened by the margin and 2 delta, and after each converged "
      "solid solve a finite element vertex becomes a PD node once it lies "
      "within 'PD zone growth radius' horizons of a node that has damage or "
      "an intact bond stretched beyond 'PD zone growth stretch' s_c (the "
      "zone grows by boxes around such nodes; the solid is solved again "
      "when it grew). A zone that would grow beyond the margin stops the "
      "run, unless 'PD zone growth remeshing' widens the margin first.",
      Anything());
    prm.add_parameter(
      "PD zone growth remeshing",
      zone_growth_remeshing,
      "Whether the mesh is refined ahead of a growing zone: at the end of a "
      "step in which a grown box has come within half the margin of the "
      "growth region's edge, the region gains the bounding box of the grown "
      "boxes widened by the margin, the cells there are refined to dx, and "
      "the run goes on from the step's state on the new mesh (its fields "
      "interpolated at the new vertices, the broken bonds kept; "
      "doc/theory_hybrid.md section 9.3). The margin is then how far the "
      "zone may grow in one step. Each refinement is printed and counted "
      "(statistics.csv 'vertices').",
      Bool());
    prm.add_parameter("PD zone growth radius",
                      zone_growth_radius,
                      "The half-width, in horizons, of the box around a "
                      "node that calls for growth whose vertices become PD.",
                      Double(1, 20));
    prm.add_parameter("PD zone growth stretch",
                      zone_growth_stretch,
                      "A node calls for growth when its damage is above "
                      "zero or one of its intact bonds is stretched beyond "
                      "this fraction of s_c.",
                      Double(0.01, 1));
    prm.leave_subsection();
  }

  void
  SolidParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Solid");
    prm.add_parameter("Critical stretch s_c",
                      critical_stretch,
                      "Bonds stretched beyond s_c break. 0: from Gc, "
                      "s_c = sqrt(5 pi Gc/(12 E delta)) in plane strain "
                      "(paper Eq. 1.13.2 with the factor pi of erratum E1), "
                      "sqrt(5 Gc/(6 E delta)) in 3D.",
                      Double(0));
    prm.add_parameter("Body force",
                      body_force,
                      "Body force per unit volume, 'bx, by[, bz]' [N/m^3]; "
                      "empty: none.",
                      Anything());
    add_selection(
      prm,
      "Solver",
      solver,
      "'newton amg': Newton on the linearised OSB tangent (Sarego et al. "
      "2016), CG preconditioned by ML multigrid with the rigid-body modes; "
      "'adr': adaptive dynamic relaxation (Kilic and Madenci 2010), the "
      "paper's method, much slower.",
      SelectionNames<SolidSolver>{{SolidSolver::newton_amg, "newton amg"},
                                  {SolidSolver::adr, "adr"}});
    add_selection(
      prm,
      "Newton operator",
      newton_operator,
      "How 'newton amg' applies the tangent K in its CG. 'matrix free': K v "
      "= -F(v) by a force evaluation (the linearised force is linear in u), "
      "and the multigrid is built on K's bond part alone, which couples each "
      "node to its family (delta) instead of 2 delta: a seventh of the "
      "entries and memory. 'assembled': the whole 2-delta tangent as a "
      "Trilinos matrix for both. Same solution to the CG tolerance; "
      "doc/benchmarks.md compares the two.",
      SelectionNames<NewtonOperator>{{NewtonOperator::matrix_free,
                                      "matrix free"},
                                     {NewtonOperator::assembled, "assembled"}});
    add_selection(
      prm,
      "Multigrid aggregation",
      multigrid_aggregation,
      "The prolongators of the solid's ML multigrid. 'smoothed': smoothed "
      "aggregation (ML's default damping 4/3). 'plain': the tentative "
      "prolongators alone (damping 0), which keeps the hierarchy smaller: "
      "at 160k nodes in 2D 10 % less peak memory and half the set-up time, "
      "for 1.8x the CG iterations; slower on coupled scenes, whose inexact "
      "solves need more iterations (doc/benchmarks.md).",
      SelectionNames<MultigridAggregation>{
        {MultigridAggregation::smoothed, "smoothed"},
        {MultigridAggregation::plain, "plain"}});
    add_selection(
      prm,
      "Multigrid reuse",
      multigrid_reuse,
      "When 'newton amg' sets its multigrid up again. The tangent changes "
      "only when bonds break or the PD zone grows, so the hierarchy is kept "
      "over the steps in between either way. 'rebuild every time': a new "
      "set-up after each breaking round that changed the tangent. 'reuse "
      "while fast': the hierarchy built before the bonds broke keeps "
      "preconditioning the CG on the current tangent (applied matrix free) "
      "as long as the CG needs at most 'Multigrid reuse iteration factor' "
      "times the iterations per tenfold reduction that it took on the "
      "tangent it was built for; a CG that needs more is stopped there, and "
      "the multigrid is set up on the current tangent and the solve done "
      "again. 'reuse within a step': the same, but only over the breaking "
      "rounds of one step; the next step that solves starts with a new "
      "set-up. A grown PD zone always sets it up again (the pattern "
      "changes). Same solution to the CG tolerance; the steps' statistics "
      "gain a column 'solid_multigrid_setups'. On Ex. 5 case 1 a kept "
      "hierarchy saved most set-ups but not time (doc/benchmarks.md, "
      "section 3). Needs 'Newton operator = matrix free'.",
      SelectionNames<MultigridReuse>{
        {MultigridReuse::rebuild_every_time, "rebuild every time"},
        {MultigridReuse::reuse_within_step, "reuse within a step"},
        {MultigridReuse::reuse_while_fast, "reuse while fast"}});
    prm.add_parameter(
      "Multigrid reuse iteration factor",
      multigrid_reuse_factor,
      "For 'Multigrid reuse' = reuse while fast or within a step: how many "
      "times the CG iterations of a freshly set-up multigrid (per tenfold "
      "reduction of the residual, averaged over its solves on the tangent "
      "it was built for) a kept one may take, and at least one iteration "
      "more, before it is set up again.",
      Double(1, 100));
    add_selection(
      prm,
      "Pore pressure force",
      pore_pressure_force,
      "How the pore pressure loads the skeleton, and how the fluid measures "
      "the skeleton's volume. 'peridynamic': the paper's pore-pressure "
      "state (Eq. 1.17, d alpha p on all bonds; a broken bond carries the "
      "crack pressure), needed wherever cracks open, with the fluid's Q1 "
      "volume Q^T u (Eq. 3.1.2); near boundaries the force, truncated with "
      "the families, is not the adjoint of Q^T (doc/verification.md, Ex. "
      "1). 'finite element': Q p, work-conjugate with Q^T. 'peridynamic "
      "dilatation': the fluid's volume alpha V_i theta_i from a PD "
      "dilatation exact for linear fields (the shape tensor), and the "
      "force its transpose, the paper's where the families are whole "
      "(doc/verification.md, Mandel's problem). The last two in "
      "'consolidation' scenes without cracks (doc/theory.md section 7).",
      SelectionNames<PorePressureForce>{
        {PorePressureForce::peridynamic, "peridynamic"},
        {PorePressureForce::peridynamic_dilatation, "peridynamic dilatation"},
        {PorePressureForce::finite_element, "finite element"}});
    add_selection(
      prm,
      "Broken bond pressure",
      broken_bond_pressure,
      "The crack pressure that the peridynamic pore force puts on both "
      "ends of a broken bond, a bond that runs through the crack. 'larger "
      "end': the larger of the two nodal pressures, which is the crack's "
      "where the crack holds the highest pressure (injection); it makes "
      "the force piecewise linear in p. 'more damaged end': the pressure "
      "of the end with the larger damage, the end nearer the crack (the "
      "mean of both when the damages are equal); linear in p for a given "
      "set of broken bonds, and right also where the crack holds a lower "
      "pressure than the rock around it. 'Fluid driven/Coupling scheme = "
      "monolithic' needs it (its Newton step is exact only for a force "
      "linear in p).",
      SelectionNames<BrokenBondPressure>{
        {BrokenBondPressure::larger_end, "larger end"},
        {BrokenBondPressure::more_damaged_end, "more damaged end"}});
    prm.add_parameter("Residual tolerance",
                      residual_tolerance,
                      "Both solvers stop when |r| <= tolerance |r_0|, r the "
                      "nodal force residual and r_0 the residual of the "
                      "prescribed displacements alone (the load to carry).",
                      Double(1e-15, 1));
    prm.add_parameter("Maximum Newton iterations",
                      max_newton_iterations,
                      "Newton steps per solve before the run stops with an "
                      "error.",
                      Integer(1));
    prm.add_parameter("Maximum ADR iterations",
                      max_adr_iterations,
                      "ADR iterations per solve before the run stops with "
                      "an error.",
                      Integer(1));
    prm.add_parameter(
      "Detach damage",
      detach_damage,
      "A node whose damage (the broken share of its weighted family, Eq. "
      "1.13.4) reaches this value is frozen like a detached node: with so "
      "few bonds left its linearised OSB stiffness is not positive, and the "
      "Newton tangent turns singular (doc/theory_fluid_driven.md section 8). 1: only "
      "nodes cut off from every support are frozen.",
      Double(0, 1));
    prm.add_parameter("Maximum cascade rounds",
                      max_cascade_rounds,
                      "Solve - break - solve rounds in one step. When the "
                      "cap is hit the step is accepted with the bonds that "
                      "still exceed s_c, and the run says so.",
                      Integer(1));
    prm.add_parameter("Maximum CG iterations",
                      max_cg_iterations,
                      "CG iterations per Newton step before the run stops "
                      "with an error.",
                      Integer(1));
    prm.leave_subsection();
  }
} // namespace hfpd
