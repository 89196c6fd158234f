#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <hfpd/parameters.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <fstream>
#include <sstream>

namespace hfpd
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  const std::vector<std::string> &
  scene_kinds()
  {
    // The selection is by name so that later scene kinds (fluid driven)
    // are added here and in HydraulicFractureProblem::run() without
    // renumbering anything.
    static const std::vector<std::string> kinds = {"flow only",
                                                   "consolidation",
                                                   "pressure driven",
                                                   "fluid driven"};
    return kinds;
  }

  namespace
  {
    std::string
    selection_of(const std::vector<std::string> &names)
    {
      std::string s;
      for (const auto &n : names)
        s += (s.empty() ? "" : "|") + n;
      return s;
    }

    std::vector<double>
    parse_doubles(const std::string &text)
    {
      std::vector<double> values;
      for (const auto &item : dealii::Utilities::split_string_list(text, ','))
        if (!item.empty())
          values.push_back(dealii::Utilities::string_to_double(item));
      return values;
    }
  } // namespace

  void
  SceneParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.declare_entry("Kind",
                      "flow only",
                      Selection(selection_of(scene_kinds())),
                      "Which physics the scene solves. 'flow only': Darcy "
                      "flow of the pore fluid in a fixed (possibly cracked) "
                      "skeleton; cracks enter through PD damage. "
                      "'consolidation': the PD skeleton and the pore fluid "
                      "coupled both ways (Biot), solved monolithically (u-p, "
                      "theta scheme, paper Sect. 3.4.1); no bonds break. "
                      "'pressure driven': a prescribed crack pressure, the "
                      "fluid seeping into the rock, and the quasi-static PD "
                      "solid breaking bonds (paper Sect. 4.3). 'fluid "
                      "driven': injection drives the crack; the staggered "
                      "scheme of paper Sect. 3.4.3 (the flow step with the "
                      "skeleton's lagged volume change, then the solid with "
                      "bond breaking, then damage, zones and aperture).");
    prm.declare_entry("Output directory",
                      "hfpd-results",
                      Anything(),
                      "Folder for VTU/PVD files, CSV files and "
                      "used_parameters.prm (created if missing).");
    prm.leave_subsection();
  }

  void
  SceneParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    kind             = prm.get("Kind");
    output_directory = prm.get("Output directory");
    prm.leave_subsection();
  }

  void
  GeometryParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    prm.declare_entry("Lower left corner",
                      "0, 0",
                      Anything(),
                      "Corner of the box with the smallest coordinates, "
                      "'x, y' in 2D or 'x, y, z' in 3D [m].");
    prm.declare_entry("Upper right corner",
                      "1, 1",
                      Anything(),
                      "Corner of the box with the largest coordinates [m].");
    prm.declare_entry("Grid spacing dx",
                      "0.01",
                      Double(1e-12),
                      "Uniform spacing of the Q1 mesh and of the PD nodes "
                      "[m]; must divide every side of the box.");
    prm.leave_subsection();
  }

  void
  GeometryParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    lower_left   = prm.get("Lower left corner");
    upper_right  = prm.get("Upper right corner");
    grid_spacing = prm.get_double("Grid spacing dx");
    prm.leave_subsection();
  }

  void
  CrackParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Cracks");
    const std::string format =
      " Segments are separated by ';', a segment is 'x1, y1 : x2, y2' [m]. "
      "Bonds crossing a segment start broken. In 3D a segment is extruded "
      "through the whole z range. A node exactly on a segment counts as "
      "lying on its left (counter-clockwise) side; scenes usually place "
      "cracks half a cell off the grid lines for symmetry.";
    prm.declare_entry("Initial cracks",
                      "",
                      Anything(),
                      "Initial (pre-existing) cracks." + format);
    prm.declare_entry("Natural cracks",
                      "",
                      Anything(),
                      "Natural cracks (pre-broken like initial cracks; kept "
                      "apart for output and later fluid-driven scenes)." +
                        format);
    prm.leave_subsection();
  }

  void
  CrackParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Cracks");
    initial_cracks = prm.get("Initial cracks");
    natural_cracks = prm.get("Natural cracks");
    prm.leave_subsection();
  }

  void
  PeridynamicParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Peridynamics");
    prm.declare_entry("Horizon ratio m",
                      "3",
                      Double(1.0, 10.0),
                      "m-ratio delta/dx: the horizon delta = m dx. Families "
                      "hold every node within delta (28 neighbours at m = 3 "
                      "in 2D).");
    prm.declare_entry(
      "Volume correction",
      "none",
      Selection("none|partial volume"),
      "How a neighbour's volume enters the bond sums. none: the whole "
      "volume V_j of every node within delta (the paper's quadrature). "
      "partial volume: V_j times the fraction of the node's cell (the "
      "dx-box centred on it) that lies inside the horizon ball, so that "
      "families reach delta + sqrt(dim) dx/2. At "
      "m = 3 it lowers the patch-test errors from 0.4-1.6 % to 0.2-0.8 % in "
      "2D and from 5-8 % to 0.02 % in 3D, for 1.6x (2D) and 2.1x (3D) the "
      "bonds (doc/verification.md).");
    prm.leave_subsection();
  }

  void
  PeridynamicParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Peridynamics");
    horizon_ratio     = prm.get_double("Horizon ratio m");
    volume_correction = prm.get("Volume correction");
    prm.leave_subsection();
  }

  void
  MaterialParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.declare_entry("Fracture energy Gc",
                      "100",
                      Double(0),
                      "Critical energy release rate [J/m^2]; gives the "
                      "critical stretch unless 'Solid/Critical stretch s_c' "
                      "is set.");
    prm.declare_entry("Young's modulus E",
                      "1e8",
                      Double(1e-12),
                      "Drained Young's modulus of the skeleton [Pa].");
    prm.declare_entry("Poisson's ratio nu",
                      "0.2",
                      Double(-0.999, 0.4999),
                      "Drained Poisson's ratio of the skeleton [-].");
    prm.declare_entry("Biot coefficient alpha",
                      "1",
                      Double(0, 1),
                      "Biot coefficient of the reservoir alpha_r [-].");
    prm.declare_entry("Porosity n_r",
                      "0.2",
                      Double(0, 1),
                      "Porosity of the reservoir [-].");
    prm.declare_entry("Permeability k_r",
                      "1e-12",
                      Double(0),
                      "Intrinsic permeability of the reservoir [m^2].");
    prm.declare_entry("Fluid bulk modulus K_w",
                      "2.2e9",
                      Double(1e-12),
                      "Bulk modulus of the pore fluid [Pa].");
    prm.declare_entry("Fluid viscosity mu_w",
                      "1e-3",
                      Double(1e-15),
                      "Dynamic viscosity of the pore fluid [Pa s].");
    prm.declare_entry(
      "Storage model",
      "biot",
      Selection("biot|given"),
      "'biot': s_r = (alpha - n_r)/K_s + n_r/K_w with the grain modulus "
      "K_s = K/(1 - alpha), K = E/(3(1 - 2 nu)) the drained bulk modulus "
      "(paper Eq. 2.2.2 with erratum E8); 'given': s_r is the entry "
      "'Storage coefficient s_r'.");
    prm.declare_entry("Storage coefficient s_r",
                      "0",
                      Double(0),
                      "Storage coefficient of the reservoir [1/Pa], used "
                      "when 'Storage model = given'.");
    prm.leave_subsection();
  }

  void
  MaterialParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    fracture_energy     = prm.get_double("Fracture energy Gc");
    youngs_modulus      = prm.get_double("Young's modulus E");
    poissons_ratio      = prm.get_double("Poisson's ratio nu");
    biot_coefficient    = prm.get_double("Biot coefficient alpha");
    porosity            = prm.get_double("Porosity n_r");
    permeability        = prm.get_double("Permeability k_r");
    fluid_bulk_modulus  = prm.get_double("Fluid bulk modulus K_w");
    fluid_viscosity     = prm.get_double("Fluid viscosity mu_w");
    storage_model       = prm.get("Storage model");
    storage_coefficient = prm.get_double("Storage coefficient s_r");
    prm.leave_subsection();
  }

  void
  FractureFlowParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Fracture flow");
    prm.declare_entry(
      "Permeability law",
      "cubic law",
      Selection("cubic law|cubic law per element width"),
      "Fracture permeability from the aperture a. 'cubic law': k_f = a^2/12 "
      "(paper Eq. 2.2.8); 'cubic law per element width': k_f = a^3/(12 h), "
      "which keeps the transmissivity of a crack smeared over an element of "
      "width h at a^3/12.");
    prm.declare_entry("Aperture a",
                      "3e-5",
                      Double(0),
                      "Crack aperture used by the permeability law [m]; with "
                      "'Aperture model = from bonds', the smallest aperture "
                      "an element gets (the hydraulic aperture of a closed "
                      "crack).");
    prm.declare_entry(
      "Aperture model",
      "given",
      Selection("given|from bonds"),
      "'given': every element uses 'Aperture a'. 'from bonds': paper "
      "Algorithm 1, each step: a node's aperture is the mean of "
      "a_ij = |xi|^d cos(beta) - |xi|^o over its broken bonds with stretch "
      ">= s_c and a_ij >= 0, an element's the mean of its nodes' (at least "
      "'Aperture a'). Needs a moving skeleton (not 'flow only').");
    prm.declare_entry("Damage threshold c1",
                      "0.2",
                      Double(0, 1),
                      "Elements with damage <= c1 are reservoir (paper "
                      "Sect. 2.2).");
    prm.declare_entry("Damage threshold c2",
                      "0.35",
                      Double(0, 1),
                      "Elements with damage >= c2 are fracture; in between "
                      "they are transition (properties interpolated linearly, "
                      "Eq. 2.2.6). Must exceed c1.");
    prm.leave_subsection();
  }

  void
  FractureFlowParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Fracture flow");
    permeability_law = prm.get("Permeability law");
    aperture         = prm.get_double("Aperture a");
    aperture_model   = prm.get("Aperture model");
    c1               = prm.get_double("Damage threshold c1");
    c2               = prm.get_double("Damage threshold c2");
    prm.leave_subsection();
  }

  constexpr std::array<const char *, 6> FlowBoundaryParameters::side_names;

  void
  FlowBoundaryParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow boundary conditions");
    for (const char *side : side_names)
      {
        prm.enter_subsection(side);
        prm.declare_entry("Type",
                          "flux",
                          Selection("flux|pressure"),
                          "'pressure': prescribed pore pressure; 'flux': "
                          "prescribed inflow per unit area (0 = impermeable).");
        prm.declare_entry("Value",
                          "0",
                          Anything(),
                          "Pressure [Pa] or inflow [m/s] as a function of "
                          "x, y (z in 3D) and t, in muparser syntax.");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void
  FlowBoundaryParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow boundary conditions");
    for (unsigned int s = 0; s < side_names.size(); ++s)
      {
        prm.enter_subsection(side_names[s]);
        sides[s].type       = prm.get("Type");
        sides[s].expression = prm.get("Value");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void
  SolidBoundaryParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Solid boundary conditions");
    prm.declare_entry(
      "Layer thickness",
      "0",
      Double(0),
      "Displacement conditions act on every node within this distance of "
      "their side [m]; 0: the boundary nodes only. A layer 2 delta thick "
      "removes the PD surface effect from the free interior.");
    for (const char *side : FlowBoundaryParameters::side_names)
      {
        prm.enter_subsection(side);
        prm.declare_entry(
          "Type",
          "free",
          Selection("free|fixed|roller|displacement|traction"),
          "'free': no condition; 'fixed': u = 0; 'roller': normal "
          "displacement 0, tangential free; 'displacement': u = Value; "
          "'traction': Value is the traction vector [Pa], applied as nodal "
          "forces on the boundary nodes.");
        prm.declare_entry("Value",
                          "",
                          Anything(),
                          "For 'displacement' [m] and 'traction' [Pa]: one "
                          "function of x, y (z in 3D) and t per component, "
                          "separated by ';'.");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void
  SolidBoundaryParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Solid boundary conditions");
    layer_thickness = prm.get_double("Layer thickness");
    for (unsigned int s = 0; s < sides.size(); ++s)
      {
        prm.enter_subsection(FlowBoundaryParameters::side_names[s]);
        sides[s].type       = prm.get("Type");
        sides[s].expression = prm.get("Value");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void
  SolidParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Solid");
    prm.declare_entry("Critical stretch s_c",
                      "0",
                      Double(0),
                      "Bonds stretched beyond s_c break. 0: from Gc, "
                      "s_c = sqrt(5 pi Gc/(12 E delta)) in plane strain "
                      "(paper Eq. 1.13.2 with the factor pi of erratum E1), "
                      "sqrt(5 Gc/(6 E delta)) in 3D.");
    prm.declare_entry("Body force",
                      "",
                      Anything(),
                      "Body force per unit volume, 'bx, by[, bz]' [N/m^3]; "
                      "empty: none.");
    prm.declare_entry(
      "Solver",
      "newton amg",
      Selection("newton amg|adr"),
      "'newton amg': Newton on the linearised OSB tangent (Sarego et al. "
      "2016), CG preconditioned by ML multigrid with the rigid-body modes; "
      "'adr': adaptive dynamic relaxation (Kilic and Madenci 2010), the "
      "paper's method, much slower.");
    prm.declare_entry(
      "Newton operator",
      "matrix free",
      Selection("matrix free|assembled"),
      "How 'newton amg' applies the tangent K in its CG. 'matrix free': K v "
      "= -F(v) by a force evaluation (the linearised force is linear in u), "
      "and the multigrid is built on K's bond part alone, which couples each "
      "node to its family (delta) instead of 2 delta: a seventh of the "
      "entries and memory. 'assembled': the whole 2-delta tangent as a "
      "Trilinos matrix for both. Same solution to the CG tolerance; "
      "doc/benchmarks.md compares the two.");
    prm.declare_entry(
      "Multigrid aggregation",
      "smoothed",
      Selection("smoothed|plain"),
      "The prolongators of the solid's ML multigrid. 'smoothed': smoothed "
      "aggregation (ML's default damping 4/3). 'plain': the tentative "
      "prolongators alone (damping 0), which keeps the hierarchy smaller: "
      "at 160k nodes in 2D 10 % less peak memory and half the set-up time, "
      "for 1.8x the CG iterations; slower on coupled scenes, whose inexact "
      "solves need more iterations (doc/benchmarks.md).");
    prm.declare_entry(
      "Pore pressure force",
      "peridynamic",
      Selection("peridynamic|finite element"),
      "How the pore pressure loads the skeleton. 'peridynamic': the paper's "
      "pore-pressure state (Eq. 1.17, d alpha p on all bonds; a broken bond "
      "carries the crack pressure), needed wherever cracks open. 'finite "
      "element': Q p, the transpose of the fluid's coupling term (Eq. "
      "3.1.2), work-conjugate with it; 'consolidation' scenes only. Near "
      "boundaries the peridynamic force, truncated with the families, is "
      "not the adjoint of Q: doc/verification.md shows what that costs in "
      "Ex. 1.");
    prm.declare_entry("Residual tolerance",
                      "1e-8",
                      Double(1e-15, 1),
                      "Both solvers stop when |r| <= tolerance |r_0|, r the "
                      "nodal force residual and r_0 the residual of the "
                      "prescribed displacements alone (the load to carry).");
    prm.declare_entry("Maximum Newton iterations",
                      "10",
                      Integer(1),
                      "Newton steps per solve before the run stops with an "
                      "error.");
    prm.declare_entry("Maximum ADR iterations",
                      "2000000",
                      Integer(1),
                      "ADR iterations per solve before the run stops with "
                      "an error.");
    prm.declare_entry(
      "Detach damage",
      "0.7",
      Double(0, 1),
      "A node whose damage (the broken share of its weighted family, Eq. "
      "1.13.4) reaches this value is frozen like a detached node: with so "
      "few bonds left its linearised OSB stiffness is not positive, and the "
      "Newton tangent turns singular (doc/theory.md section 8). 1: only "
      "nodes cut off from every support are frozen.");
    prm.declare_entry("Maximum cascade rounds",
                      "500",
                      Integer(1),
                      "Solve - break - solve rounds in one step. When the "
                      "cap is hit the step is accepted with the bonds that "
                      "still exceed s_c, and the run says so.");
    prm.declare_entry("Maximum CG iterations",
                      "2000",
                      Integer(1),
                      "CG iterations per Newton step before the run stops "
                      "with an error.");
    prm.leave_subsection();
  }

  void
  SolidParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Solid");
    critical_stretch      = prm.get_double("Critical stretch s_c");
    body_force            = prm.get("Body force");
    solver                = prm.get("Solver");
    newton_operator       = prm.get("Newton operator");
    multigrid_aggregation = prm.get("Multigrid aggregation");
    pore_pressure_force   = prm.get("Pore pressure force");
    residual_tolerance    = prm.get_double("Residual tolerance");
    max_newton_iterations = prm.get_integer("Maximum Newton iterations");
    max_adr_iterations    = prm.get_integer("Maximum ADR iterations");
    max_cascade_rounds    = prm.get_integer("Maximum cascade rounds");
    detach_damage         = prm.get_double("Detach damage");
    max_cg_iterations     = prm.get_integer("Maximum CG iterations");
    prm.leave_subsection();
  }

  void
  PressureDrivenParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Pressure driven");
    prm.declare_entry("Crack pressure",
                      "0",
                      Anything(),
                      "Pore pressure prescribed on the nodes of the "
                      "fracture-zone elements, a function of t [Pa] "
                      "(paper Sect. 4.3: 60.5e6*t/2200).");
    prm.declare_entry("Two-way coupling",
                      "false",
                      Bool(),
                      "false: the paper's Sect. 4.3, the flow does not see "
                      "the skeleton. true: the flow also sees the "
                      "skeleton's volume change, Q^T du, coupled as 'Fluid "
                      "driven/Coupling scheme' says (doc/verification.md, "
                      "Ex. 3 two-way).");
    prm.leave_subsection();
  }

  void
  PressureDrivenParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Pressure driven");
    crack_pressure = prm.get("Crack pressure");
    two_way        = prm.get_bool("Two-way coupling");
    prm.leave_subsection();
  }

  void
  FluidDrivenParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Fluid driven");
    prm.declare_entry(
      "Coupling scheme",
      "fixed stress",
      Selection("staggered|stabilised staggered|fixed stress"),
      "How the flow and the solid are coupled within a step. 'staggered': "
      "the paper's Sect. 3.4.3, one flow solve with the skeleton's lagged "
      "volume change Q^T (u^n - u^{n-1}), then one solid solve; it is "
      "stable only for a weak coupling, alpha^2/(S K_dr) below about 1 "
      "(doc/theory.md section 8). 'stabilised staggered': the same single "
      "pass with beta (dp^{n+1} - dp^n), beta = alpha^2/K_dr, added to the "
      "flow row, which damps the lagged coupling for any strength at the "
      "cost of one pass. 'fixed stress': the same two solves "
      "iterated within the step with the fixed-stress storage "
      "alpha^2/K_dr added to the flow matrix, until the pressure stops "
      "changing; it converges to the implicit coupled step for any "
      "coupling strength.");
    prm.declare_entry("Coupling tolerance",
                      "1e-6",
                      Double(0),
                      "'fixed stress': stop when max |p^{k+1} - p^k| <= "
                      "max(tolerance * max |p^{k+1} - p^n|, "
                      "'Solid/Residual tolerance' * max |p^{k+1}|): the "
                      "second term, the accuracy the solid is solved to, "
                      "takes over near a steady state.");
    prm.declare_entry("Maximum coupling iterations",
                      "50",
                      Integer(1),
                      "'fixed stress': iterations per step and round of "
                      "bond breaking before the run stops with an error.");
    prm.declare_entry(
      "Inner solid reduction",
      "0.3",
      Double(0, 0.9),
      "'fixed stress': 0 solves the solid to 'Solid/Residual tolerance' in "
      "every coupling iteration. A value r in (0, 0.9] makes each inner "
      "solid solve one Newton step whose CG only cuts the solid residual "
      "by r (newton amg; adr always solves fully), so that the solid "
      "converges together with the pressure. Either way bonds break once "
      "the pressure and the solid have both converged, and the iteration "
      "goes on until a converged state breaks no bond (doc/theory.md "
      "section 8).");
    prm.declare_entry(
      "Initial guess",
      "extrapolated",
      Selection("previous step|extrapolated"),
      "'fixed stress': where the iteration starts. 'previous step': p^n "
      "and u^n. 'extrapolated': 2 p^n - p^{n-1} and 2 u^n - u^{n-1} (not "
      "on frozen nodes), except on the step after bonds broke, when the "
      "last change holds a jump.");
    prm.leave_subsection();
  }

  void
  FluidDrivenParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Fluid driven");
    coupling_scheme    = prm.get("Coupling scheme");
    tolerance          = prm.get_double("Coupling tolerance");
    max_iterations     = prm.get_integer("Maximum coupling iterations");
    inner_solid_reduction = prm.get_double("Inner solid reduction");
    extrapolate           = prm.get("Initial guess") == "extrapolated";
    prm.leave_subsection();
  }

  void
  InjectionParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Injection");
    prm.declare_entry("Points",
                      "",
                      Anything(),
                      "Injection points separated by ';', each 'x, y' (or "
                      "'x, y, z') [m].");
    prm.declare_entry("Rates",
                      "",
                      Anything(),
                      "One rate per point separated by ';', each a function "
                      "of t [m^3/s; m^2/s per unit thickness in 2D]. "
                      "Positive rates inject fluid.");
    prm.leave_subsection();
  }

  void
  InjectionParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Injection");
    points = prm.get("Points");
    rates  = prm.get("Rates");
    prm.leave_subsection();
  }

  void
  TimeParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    prm.declare_entry("End time", "1", Double(0), "End of the run [s].");
    prm.declare_entry("Time step",
                      "0.01",
                      Double(1e-300),
                      "Time step dt [s]; steps are shortened to land "
                      "exactly on sample and verification times.");
    prm.declare_entry("Refined time step",
                      "0",
                      Double(0),
                      "If > 0: the time step after 'Refine after' [s], to "
                      "resolve an event (crack initiation) finely after a "
                      "coarse approach.");
    prm.declare_entry("Refine after",
                      "0",
                      Double(0),
                      "Time from which 'Refined time step' is used [s].");
    prm.declare_entry("Theta",
                      "1",
                      Double(0.5, 1),
                      "Theta of the time scheme (Eq. 3.3.2): 1 implicit "
                      "Euler (safe), 0.5 Crank-Nicolson (oscillates after "
                      "sudden loads).");
    prm.declare_entry(
      "Storage matrix",
      "consistent",
      Selection("consistent|lumped"),
      "'consistent': S = int N^T s N as in the paper (Eq. 3.1.4); 'lumped': "
      "its row sums on the diagonal, which keeps p between its boundary and "
      "initial values where storage dominates (nearly impermeable rock next "
      "to a crack, small dt), at the price of a little more smearing.");
    prm.leave_subsection();
  }

  void
  TimeParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    end_time       = prm.get_double("End time");
    time_step         = prm.get_double("Time step");
    refined_time_step = prm.get_double("Refined time step");
    refine_after      = prm.get_double("Refine after");
    theta          = prm.get_double("Theta");
    storage_matrix = prm.get("Storage matrix");
    prm.leave_subsection();
  }

  void
  LinearSolverParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    prm.declare_entry("Type",
                      "cg amg",
                      Selection("cg amg|cg amg low memory|direct"),
                      "'cg amg': Trilinos CG preconditioned by ML smoothed-"
                      "aggregation multigrid (fastest); 'cg amg low memory': "
                      "unsmoothed aggregation with a W-cycle (about 15 % less "
                      "memory, more CG iterations); 'direct': Trilinos "
                      "Amesos (KLU) sparse direct solver, for small problems.");
    prm.declare_entry("Relative tolerance",
                      "1e-10",
                      Double(1e-16, 1),
                      "CG stops when |r| <= tolerance |b|.");
    prm.declare_entry("Maximum iterations",
                      "1000",
                      Integer(1),
                      "CG iterations before the run stops with an error.");
    prm.leave_subsection();
  }

  void
  LinearSolverParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    type               = prm.get("Type");
    relative_tolerance = prm.get_double("Relative tolerance");
    max_iterations     = prm.get_integer("Maximum iterations");
    prm.leave_subsection();
  }

  void
  OutputParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Screen",
                      "progress",
                      Selection("progress|quiet"),
                      "'progress': one line per output step; 'quiet': only "
                      "the verification summary (for tests).");
    prm.declare_entry("Write VTU",
                      "true",
                      Bool(),
                      "Write VTU/PVTU/PVD files of the mesh fields and the "
                      "PD nodes.");
    prm.declare_entry("Output interval",
                      "10",
                      Integer(1),
                      "Write VTU files and a progress line every this many "
                      "steps (and at the last step).");
    prm.declare_entry("Timing",
                      "false",
                      Bool(),
                      "Print a TimerOutput table (setup, assembly, solve, "
                      "output) at the end.");
    prm.declare_entry("Probe points",
                      "",
                      Anything(),
                      "Points separated by ';' where the pressure is written "
                      "to probes.csv every step.");
    prm.declare_entry("Sample lines",
                      "",
                      Anything(),
                      "Lines separated by ';', each 'x1, y1 : x2, y2 : n' "
                      "with n sample points; one CSV per line and sample "
                      "time.");
    prm.declare_entry("Sample times",
                      "",
                      List(Double(0)),
                      "Times at which the sample lines are written [s].");
    prm.leave_subsection();
  }

  void
  OutputParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    screen       = prm.get("Screen");
    write_vtu    = prm.get_bool("Write VTU");
    interval     = prm.get_integer("Output interval");
    timing       = prm.get_bool("Timing");
    probe_points = prm.get("Probe points");
    sample_lines = prm.get("Sample lines");
    sample_times = parse_doubles(prm.get("Sample times"));
    prm.leave_subsection();
  }

  void
  VerificationParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Verification");
    prm.declare_entry(
      "Exact solution",
      "none",
      Selection("none|single crack diffusion|sneddon|1d consolidation"),
      "'single crack diffusion': paper Ex. 2, P/P0 along the first initial "
      "crack against Eq. 4.3 (pressure P0 on the crack's start x = x1, "
      "diffusivity D = K_w k_f/mu_w); 'sneddon': paper Ex. 3, the half "
      "opening along the first initial crack against Eq. 4.5 at the "
      "'Check times', and the crack pressure at initiation against "
      "Griffith's; '1d consolidation': paper Ex. 1, p/P0 and u/(a P0 L) on "
      "the central axis of a column loaded and drained on its Left side "
      "against Eqs. 4.1-4.2 at the 'Check times' (P0 = 'Reference pressure "
      "P0'); written to verification.csv.");
    prm.declare_entry("Check times",
                      "",
                      List(Double(0)),
                      "'sneddon': times at which the opening is compared; "
                      "'1d consolidation': times at which p and u are "
                      "compared (0: the undrained state at 0+) [s].");
    prm.declare_entry("Reference pressure P0",
                      "9.5e6",
                      Double(1e-300),
                      "Pressure that normalises the computed and exact "
                      "pressures [Pa].");
    prm.declare_entry("Dimensionless times T_d",
                      "0.1, 0.2, 0.3, 0.5",
                      List(Double(1e-12)),
                      "T_d = D t/L^2 at which the profile is compared.");
    prm.declare_entry("Number of points",
                      "20",
                      Integer(1),
                      "Comparison points x/L = k/n, k = 1..n, along the "
                      "crack.");
    prm.declare_entry("Tolerance",
                      "0.03",
                      Double(0),
                      "Target for max |P - P_exact|/P0; the summary says "
                      "whether it is met.");
    prm.declare_entry(
      "Remote stress",
      "",
      Anything(),
      "'sneddon' with a dry crack ('Pressure driven/Crack pressure' = 0): "
      "the remote uniaxial stress sigma_yy(t) [Pa] that the solid boundary "
      "conditions apply, a function of t. The opening, the first break and "
      "the propagation are then reported at the load sigma instead of the "
      "crack pressure: by superposition a crack under remote sigma opens "
      "and grows as under the internal pressure p = sigma (Griffith's test "
      "of the solid alone, prm/griffith_tension_mesh1.prm). Empty: the load "
      "is the crack pressure.");
    prm.leave_subsection();
  }

  void
  VerificationParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Verification");
    exact_solution      = prm.get("Exact solution");
    remote_stress       = prm.get("Remote stress");
    reference_pressure  = prm.get_double("Reference pressure P0");
    dimensionless_times = parse_doubles(prm.get("Dimensionless times T_d"));
    check_times         = parse_doubles(prm.get("Check times"));
    n_points            = prm.get_integer("Number of points");
    tolerance           = prm.get_double("Tolerance");
    prm.leave_subsection();
  }

  void
  Parameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Dimension",
                      "2",
                      Integer(2, 3),
                      "2: plane strain / plane flow; 3: three dimensions.");
    SceneParameters::declare(prm);
    GeometryParameters::declare(prm);
    CrackParameters::declare(prm);
    PeridynamicParameters::declare(prm);
    MaterialParameters::declare(prm);
    FractureFlowParameters::declare(prm);
    FlowBoundaryParameters::declare(prm);
    SolidBoundaryParameters::declare(prm);
    SolidParameters::declare(prm);
    PressureDrivenParameters::declare(prm);
    FluidDrivenParameters::declare(prm);
    InjectionParameters::declare(prm);
    TimeParameters::declare(prm);
    LinearSolverParameters::declare(prm);
    OutputParameters::declare(prm);
    VerificationParameters::declare(prm);
  }

  void
  Parameters::parse(ParameterHandler &prm)
  {
    dimension = prm.get_integer("Dimension");
    scene.parse(prm);
    geometry.parse(prm);
    cracks.parse(prm);
    peridynamics.parse(prm);
    material.parse(prm);
    fracture.parse(prm);
    flow_boundary.parse(prm);
    solid_boundary.parse(prm);
    solid.parse(prm);
    pressure_driven.parse(prm);
    fluid_driven.parse(prm);
    injection.parse(prm);
    time.parse(prm);
    linear_solver.parse(prm);
    output.parse(prm);
    verification.parse(prm);
  }

  namespace
  {
    // deal.II's exception text carries the file, line, entry, value and
    // pattern in its "additional information"; keep only that part.
    std::string
    message_of(const dealii::ExceptionBase &e)
    {
      std::ostringstream s;
      e.print_info(s);
      std::string text = s.str();
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
      while (!text.empty() && (text.front() == '\n' || text.front() == ' '))
        text.erase(0, 1);
      return text;
    }
  } // namespace

  namespace
  {
    // ParameterHandler's JSON keys encode every character that is not a
    // letter or digit as '_' and two hex digits.
    std::string
    demangle(const std::string &s)
    {
      std::string out;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i] == '_' && i + 2 < s.size())
          {
            out +=
              static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
          }
        else
          out += s[i];
      return out;
    }

    void
    print_tree(const boost::property_tree::ptree &tree,
               std::ostream                      &out,
               const std::string                 &indent)
    {
      // Entries first, then subsections, as in a .prm file.
      for (const auto &[key, node] : tree)
        if (node.get_optional<std::string>("value"))
          {
            for (const auto &line : dealii::Utilities::break_text_into_lines(
                   node.get<std::string>("documentation", ""), 76))
              out << indent << "# " << line << '\n';
            out << indent << "#   default: '"
                << node.get<std::string>("default_value") << "'  allowed: "
                << node.get<std::string>("pattern_description") << '\n'
                << indent << "set " << demangle(key) << " = "
                << node.get<std::string>("value") << "\n\n";
          }
      for (const auto &[key, node] : tree)
        if (!node.get_optional<std::string>("value"))
          {
            out << indent << "subsection " << demangle(key) << '\n';
            print_tree(node, out, indent + "  ");
            out << indent << "end\n\n";
          }
    }
  } // namespace

  void
  Parameters::print_documented(ParameterHandler &prm, std::ostream &out)
  {
    std::stringstream json;
    prm.print_parameters(json, ParameterHandler::JSON);
    boost::property_tree::ptree tree;
    boost::property_tree::read_json(json, tree);
    out << "# hfpd parameters: every entry with its documentation, default "
           "and allowed values\n\n";
    print_tree(tree, out, "");
  }

  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto begin = s.find_first_not_of(" \t\r");
      if (begin == std::string::npos)
        return "";
      return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
    }

    std::string
    names_in(const boost::property_tree::ptree &node, const bool entries)
    {
      std::string list;
      for (const auto &[key, child] : node)
        if (child.get_optional<std::string>("value").has_value() == entries)
          list += (list.empty() ? "" : ", ") + ("'" + demangle(key) + "'");
      return list.empty() ? "(none)" : list;
    }

    // deal.II says that an entry is unknown but not which ones exist; this
    // pass over the text says both, with the line and the subsection.
    void
    check_names(ParameterHandler  &prm,
                const std::string &text,
                const std::string &name)
    {
      std::stringstream json;
      prm.print_parameters(json, ParameterHandler::JSON);
      boost::property_tree::ptree tree;
      boost::property_tree::read_json(json, tree);
      std::vector<const boost::property_tree::ptree *> stack = {&tree};
      std::vector<std::string>                         path;
      const auto where = [&]() {
        std::string w;
        for (const auto &p : path)
          w += (w.empty() ? "" : "/") + p;
        return w.empty() ? std::string("the top level") :
                           "subsection '" + w + "'";
      };
      const auto find = [&](const std::string &wanted, const bool entry)
        -> const boost::property_tree::ptree * {
        for (const auto &[key, child] : *stack.back())
          if (demangle(key) == wanted &&
              child.get_optional<std::string>("value").has_value() == entry)
            return &child;
        return nullptr;
      };

      std::istringstream in(text);
      std::string        line, joined;
      unsigned int       number = 0, start = 0;
      while (std::getline(in, line))
        {
          ++number;
          line = line.substr(0, line.find('#'));
          if (joined.empty())
            start = number;
          if (!trim(line).empty() && trim(line).back() == '\\')
            {
              joined += trim(line).substr(0, trim(line).size() - 1) + " ";
              continue;
            }
          line = trim(joined + line);
          joined.clear();
          const std::string at = "line " + std::to_string(start) + " of '" +
                                 name + "': ";
          if (line.rfind("subsection ", 0) == 0)
            {
              const std::string sub = trim(line.substr(11));
              const auto       *child = find(sub, false);
              if (!child)
                throw InputError(at + "there is no subsection '" + sub +
                                 "' in " + where() + "; allowed: " +
                                 names_in(*stack.back(), false) + ".");
              stack.push_back(child);
              path.push_back(sub);
            }
          else if (line == "end" && stack.size() > 1)
            {
              stack.pop_back();
              path.pop_back();
            }
          else if (line.rfind("set ", 0) == 0)
            {
              const std::string entry =
                trim(line.substr(4, line.find('=') - 4));
              if (!find(entry, true))
                throw InputError(at + "there is no entry '" + entry +
                                 "' in " + where() + "; allowed: " +
                                 names_in(*stack.back(), true) + ".");
            }
        }
    }
  } // namespace

  void
  Parameters::read(ParameterHandler &prm, const std::string &filename)
  {
    declare(prm);
    std::ifstream file(filename);
    if (!file)
      throw InputError("cannot open the parameter file '" + filename + "'.");
    std::stringstream text;
    text << file.rdbuf();
    check_names(prm, text.str(), filename);
    try
      {
        prm.parse_input(filename,
                        "",
                        /*skip_undefined=*/false,
                        /*assert_mandatory_entries_are_found=*/false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError("in parameter file '" + filename + "':\n" +
                         message_of(e));
      }
    parse(prm);
  }

  void
  Parameters::read_from_string(ParameterHandler  &prm,
                               const std::string &text,
                               const std::string &name)
  {
    declare(prm);
    check_names(prm, text, name);
    try
      {
        prm.parse_input_from_string(text, name);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError("in parameter file '" + name + "':\n" + message_of(e));
      }
    parse(prm);
  }
} // namespace hfpd
