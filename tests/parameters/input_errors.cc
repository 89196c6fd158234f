// Bad input is refused with a message that names the entry, the value and
// what is allowed: unknown entries, malformed and out-of-range values, and
// inconsistent scenes and materials. Each case goes through what the
// driver checks before anything is written: the scene, the scene kind's
// and the exact-solution check's requirements, the coupling.
#include <hfpd/coupling/damage_permeability_coupling.h>
#include <hfpd/scene.h>
#include <hfpd/scene_kinds/scene_kind.h>
#include <hfpd/time_grid.h>
#include <hfpd/verification/exact_solution_check.h>

#include "../tests.h"

template <int dim>
void
check_scene(const hfpd::Parameters &prm)
{
  hfpd::TimeGrid::check(prm);
  const hfpd::Scene<dim> scene(prm);
  hfpd::SceneKind<dim>::registry()
    .create(prm.scene.kind, prm)
    ->check(scene, prm);
  if (prm.verification.exact_solution != "none")
    hfpd::ExactSolutionCheck<dim>::registry().create(
      prm.verification.exact_solution, scene, prm);
}

void
try_input(std::ofstream &log, const std::string &what, const std::string &text)
{
  log << "* " << what << std::endl;
  try
    {
      const hfpd::Parameters &prm = parameters_from(text);
      if (prm.dimension == 2)
        check_scene<2>(prm);
      else
        check_scene<3>(prm);
      hfpd::DamagePermeabilityCoupling<2> coupling(prm);
      log << "  accepted" << std::endl;
    }
  catch (const hfpd::InputError &e)
    {
      log << "  refused: " << e.what() << std::endl;
    }
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  try_input(log,
            "unknown entry",
            "subsection Time\n set Time stepp = 0.1\nend\n");
  try_input(log,
            "unknown subsection",
            "subsection Tmie\n set Theta = 1\nend\n");
  try_input(log,
            "out-of-range value",
            "subsection Time\n set Theta = 0.3\nend\n");
  try_input(log,
            "malformed value",
            "subsection Geometry\n set Grid spacing dx = abc\nend\n");
  try_input(log,
            "unknown selection",
            "subsection Scene\n set Kind = flow\nend\n");
  try_input(log,
            "dx does not divide the box",
            "subsection Geometry\n set Grid spacing dx = 0.03\nend\n");
  try_input(
    log,
    "crack outside the domain",
    "subsection Cracks\n set Initial cracks = 0.5, 0.5 : 1.5, 0.5\nend\n");
  try_input(log,
            "probe outside the domain",
            "subsection Output\n set Probe points = 0.5, 2\nend\n");
  try_input(log,
            "c1 >= c2",
            "subsection Fracture flow\n set Damage threshold c1 = 0.4\nend\n");
  try_input(log,
            "horizon smaller than dx",
            "subsection Peridynamics\n set Horizon ratio m = 0.5\nend\n");
  try_input(
    log,
    "point with the wrong dimension",
    "set Dimension = 3\nsubsection Geometry\n set Lower left corner = 0, 0\nend\n");
  try_input(
    log,
    "malformed function",
    "subsection Flow boundary conditions\n subsection Left\n  set Value = 1e6*(t\n end\nend\n");
  try_input(
    log,
    "rates do not match points",
    "subsection Injection\n set Points = 0.5, 0.5\n set Rates = \nend\n");
  try_input(log,
            "no storage and no permeability",
            "subsection Material\n set Permeability k_r = 0\n"
            " set Porosity n_r = 0\n set Biot coefficient alpha = 1\nend\n");
  const std::string pressure_driven =
    "subsection Scene\n set Kind = pressure driven\nend\n"
    "subsection Solid boundary conditions\n subsection Left\n"
    "  set Type = fixed\n end\nend\n"
    "subsection Cracks\n set Initial cracks = 0.4, 0.5 : 0.6, 0.5\nend\n";
  try_input(log,
            "PD zone: a box that leaves the domain",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.2, 0.2 : 1.2, 0.8\n"
              "end\n");
  try_input(log,
            "PD zone: a box narrower than 2 delta",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.2, 0.45 : 0.8, 0.5"
              "\nend\n");
  try_input(log,
            "PD zone: a box that is not a box",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.2, 0.2\nend\n");
  try_input(log,
            "PD zone: a crack without a horizon to spare",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.41, 0.2 : 0.8, 0.8"
              "\nend\n");
  const std::string consolidation_zone =
    "subsection Scene\n set Kind = consolidation\nend\n"
    "subsection Solid boundary conditions\n subsection Left\n"
    "  set Type = fixed\n end\nend\n"
    "subsection Peridynamics\n set PD zone = 0.2, 0.2 : 0.8, 0.8\n"
    "end\n";
  try_input(log,
            "PD zone in a consolidation scene (valid)",
            consolidation_zone);
  try_input(log,
            "PD zone with the PD dilatation's pore force",
            consolidation_zone + "subsection Solid\n"
                                 " set Pore pressure force = peridynamic "
                                 "dilatation\nend\n");
  try_input(log,
            "PD zone growth in a consolidation scene",
            consolidation_zone + "subsection Peridynamics\n"
                                 " set PD zone growth margin = 0.1\nend\n");
  try_input(log,
            "PD zone around the crack (valid)",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6"
              "\nend\n");
  const std::string graded =
    pressure_driven +
    "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6\nend\n"
    "subsection Geometry\n set Far-field coarsening levels = 2\nend\n";
  try_input(log,
            "graded mesh without a PD zone",
            pressure_driven + "subsection Geometry\n"
                              " set Far-field coarsening levels = 2\nend\n");
  try_input(log,
            "graded mesh whose far-field cell does not nest in the box",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6"
              "\nend\nsubsection Geometry\n"
              " set Far-field coarsening levels = 3\nend\n");
  // An entry may be set once per file: the fluid-driven scene is the
  // graded one with its kind replaced.
  std::string graded_fluid_driven = graded;
  graded_fluid_driven.replace(graded_fluid_driven.find("pressure driven"),
                              std::string("pressure driven").size(),
                              "fluid driven");
  try_input(log,
            "graded mesh in a monolithic fluid-driven scene (valid)",
            graded_fluid_driven +
              "subsection Injection\n set Points = 0.5, 0.5\n"
              " set Rates = 1e-4\nend\n"
              "subsection Solid\n"
              " set Broken bond pressure = more damaged end\nend\n"
              "subsection Fluid driven\n"
              " set Coupling scheme = monolithic\nend\n");
  try_input(log,
            "graded mesh with a traction side",
            graded + "subsection Solid boundary conditions\n"
                     " subsection Right\n  set Type = traction\n"
                     "  set Value = 1e6; 0\n end\nend\n");
  try_input(log, "graded mesh around the crack (valid)", graded);
  try_input(log,
            "PD zone growth without a PD zone",
            pressure_driven + "subsection Peridynamics\n"
                              " set PD zone growth margin = 0.1\nend\n");
  try_input(log,
            "PD zone growth in a scene kind without a solid",
            "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6\n"
            " set PD zone growth margin = 0.1\nend\n");
  try_input(log,
            "PD zone growth with a negative margin",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6"
              "\n set PD zone growth margin = -0.1\nend\n");
  try_input(log,
            "PD zone growth margin with three lengths in 2D",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6"
              "\n set PD zone growth margin = 0.1, 0.1, 0.1\nend\n");
  try_input(log,
            "PD zone growth margin that is not a number",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.3, 0.4 : 0.7, 0.6"
              "\n set PD zone growth margin = 0.1, wide\nend\n");
  try_input(log,
            "PD zone growth margin per axis around the crack (valid)",
            graded + "subsection Peridynamics\n"
                     " set PD zone growth margin = 0.1, 0\nend\n");
  try_input(log,
            "PD zone growth around the crack on a graded mesh (valid)",
            graded + "subsection Peridynamics\n"
                     " set PD zone growth margin = 0.1\nend\n");
  try_input(log,
            "PD zone with the ADR solver",
            pressure_driven +
              "subsection Peridynamics\n set PD zone = 0.2, 0.2 : 0.8, 0.8"
              "\nend\nsubsection Solid\n set Solver = adr\nend\n");
  try_input(log,
            "negative Biot storage (alpha below the porosity)",
            "subsection Material\n set Biot coefficient alpha = 0\n"
            " set Porosity n_r = 0.4\n set Young's modulus E = 1e8\n"
            " set Fluid bulk modulus K_w = 1e8\nend\n");
  try_input(log,
            "fluid driven without an injection point",
            "subsection Scene\n set Kind = fluid driven\nend\n"
            "subsection Solid boundary conditions\n subsection Left\n"
            "  set Type = fixed\n end\nend\n");
  try_input(log,
            "the monolithic fluid-driven step with the larger end's pressure",
            "subsection Scene\n set Kind = fluid driven\nend\n"
            "subsection Injection\n set Points = 0.5, 0.5\n"
            " set Rates = 1e-4\nend\n"
            "subsection Fluid driven\n set Coupling scheme = monolithic\nend\n"
            "subsection Solid boundary conditions\n subsection Left\n"
            "  set Type = fixed\n end\nend\n");
  try_input(
    log,
    "aperture from bonds in a flow-only scene",
    "subsection Fracture flow\n set Aperture model = from bonds\nend\n");
  try_input(log,
            "remote stress without the Sneddon check",
            "subsection Verification\n set Remote stress = 1e6*t\nend\n");
  try_input(log,
            "remote stress on a pressurised crack",
            "subsection Scene\n set Kind = pressure driven\nend\n"
            "subsection Cracks\n set Initial cracks = 0.2, 0.505 : 0.8, "
            "0.505\nend\n"
            "subsection Pressure driven\n set Crack pressure = 1e6*t\nend\n"
            "subsection Solid boundary conditions\n subsection Left\n"
            "  set Type = fixed\n end\nend\n"
            "subsection Verification\n set Exact solution = sneddon\n"
            " set Remote stress = 1e6*t\nend\n");
  const std::string solid_sides = "subsection Solid boundary conditions\n";
  try_input(log,
            "per-component condition with one entry in 2D",
            solid_sides + " subsection Left\n  set Type = components\n"
                          "  set Value = fixed\n end\nend\n");
  try_input(log,
            "per-component condition with a malformed function",
            solid_sides + " subsection Left\n  set Type = components\n"
                          "  set Value = fixed; 1e-3*q\n end\nend\n");
  try_input(log,
            "two rigid plates",
            solid_sides +
              " subsection Bottom\n  set Type = rigid plate\n end\n"
              " subsection Top\n  set Type = rigid plate\n end\nend\n");
  try_input(log,
            "a rigid plate with a malformed load",
            solid_sides + " subsection Top\n  set Type = rigid plate\n"
                          "  set Value = 1e5*x\n end\nend\n");
  try_input(log,
            "an unknown plate load",
            solid_sides + " subsection Top\n  set Type = rigid plate\n"
                          "  set Plate load = pressure\n end\nend\n");
  try_input(log,
            "a force plate in a fluid-driven scene",
            "subsection Scene\n set Kind = fluid driven\nend\n"
            "subsection Injection\n set Points = 0.5, 0.5\n"
            " set Rates = 1e-4\nend\n" +
              solid_sides +
              " subsection Bottom\n  set Type = fixed\n end\n"
              " subsection Top\n  set Type = rigid plate\n"
              "  set Value = 1e5\n end\nend\n");
  try_input(log,
            "a force plate alone (nothing anchors the solid)",
            "subsection Scene\n set Kind = consolidation\nend\n" + solid_sides +
              " subsection Top\n  set Type = rigid plate\n"
              "  set Value = 1e5\n end\nend\n");
  try_input(log,
            "a force plate on a roller-supported consolidation block",
            "subsection Scene\n set Kind = consolidation\nend\n" + solid_sides +
              " subsection Left\n  set Type = components\n"
              "  set Value = fixed; free\n end\n"
              " subsection Bottom\n  set Type = roller\n end\n"
              " subsection Top\n  set Type = rigid plate\n"
              "  set Value = 1e5*t\n end\nend\n");
  try_input(log,
            "the PD dilatation's volume in a fluid-driven scene",
            "subsection Scene\n set Kind = fluid driven\nend\n"
            "subsection Injection\n set Points = 0.5, 0.5\n"
            " set Rates = 1e-4\nend\n"
            "subsection Solid\n set Pore pressure force = peridynamic "
            "dilatation\nend\n"
            "subsection Solid boundary conditions\n subsection Left\n"
            "  set Type = fixed\n end\nend\n");
  try_input(log,
            "the PD dilatation's volume in a cracked consolidation scene",
            "subsection Scene\n set Kind = consolidation\nend\n"
            "subsection Solid\n set Pore pressure force = peridynamic "
            "dilatation\nend\n"
            "subsection Cracks\n set Initial cracks = 0.2, 0.505 : 0.8, "
            "0.505\nend\n"
            "subsection Solid boundary conditions\n subsection Left\n"
            "  set Type = fixed\n end\nend\n");
  try_input(log,
            "Mandel's check on a box without the plate",
            "subsection Scene\n set Kind = consolidation\nend\n"
            "subsection Material\n set Storage model = given\n"
            " set Storage coefficient s_r = 1e-9\nend\n"
            "subsection Verification\n set Exact solution = mandel\nend\n"
            "subsection Solid boundary conditions\n subsection Left\n"
            "  set Type = fixed\n end\nend\n");
  // Holes ('Geometry/Holes').
  const std::string hole_pressure =
    "subsection Scene\n set Kind = pressure driven\nend\n"
    "subsection Solid boundary conditions\n subsection Left\n"
    "  set Type = fixed\n end\nend\n";
  try_input(log,
            "a hole outside the domain",
            "subsection Geometry\n set Holes = 0.95, 0.5, 0.1\nend\n");
  try_input(log,
            "a hole's radius below dx",
            "subsection Geometry\n set Holes = 0.5, 0.5, 0.005\nend\n");
  try_input(log,
            "a hole without its radius",
            "subsection Geometry\n set Holes = 0.5, 0.5\nend\n");
  try_input(log,
            "a 2D hole with an axis",
            "subsection Geometry\n set Holes = 0.5, 0.5, 0.1 : 0, 0, 1\nend\n");
  const std::string cube =
    "set Dimension = 3\nsubsection Geometry\n set Lower left corner = 0, 0, "
    "0\n set Upper right corner = 1, 1, 1\n set Grid spacing dx = 0.05\n";
  try_input(log,
            "a cylinder with a zero axis",
            cube + " set Holes = 0.5, 0.5, 0.5, 0.1 : 0, 0, 0\nend\n");
  try_input(log,
            "a ball outside the domain",
            cube + " set Holes = 0.5, 0.5, 0.95, 0.1\nend\n");
  try_input(log,
            "a cylinder along z (valid)",
            cube + " set Holes = 0.5, 0.5, 0.5, 0.1 : 0, 0, 2\nend\n" +
              hole_pressure);
  try_input(log,
            "a hole outside the PD zone",
            "subsection Geometry\n set Holes = 0.5, 0.5, 0.1\nend\n"
            "subsection Peridynamics\n set PD zone = 0.3, 0.3 : 0.6, "
            "0.7\nend\n" +
              hole_pressure);
  try_input(log,
            "a hole in the PD zone (valid)",
            "subsection Geometry\n set Holes = 0.5, 0.5, 0.1\nend\n"
            "subsection Peridynamics\n set PD zone = 0.3, 0.3 : 0.7, "
            "0.7\nend\n" +
              hole_pressure);
  try_input(log,
            "Lame's check without a hole",
            hole_pressure +
              "subsection Cracks\n set Initial cracks = 0.2, 0.505 : 0.8, "
              "0.505\nend\n"
              "subsection Verification\n set Exact solution = lame\n set "
              "Check times = 1\nend\n");
  try_input(log,
            "Lame's check with b inside the hole",
            hole_pressure +
              "subsection Geometry\n set Holes = 0.5, 0.5, 0.1\nend\n"
              "subsection Verification\n set Exact solution = lame\n set "
              "Check times = 1\n set Outer radius = 0.05\nend\n");
  // Planar cracks (3D).
  try_input(log,
            "a planar crack in 2D",
            "subsection Cracks\n set Initial planar cracks = disc: 0.5, 0.5, "
            "0.5 : 0, 0, 1 : 0.1\nend\n");
  const std::string planar =
    "\nend\nsubsection Cracks\n set Initial planar cracks = ";
  try_input(log,
            "a disc with a zero normal",
            cube + planar + "disc: 0.5, 0.5, 0.5 : 0, 0, 0 : 0.1\nend\n");
  try_input(log,
            "a disc's radius below dx",
            cube + planar + "disc: 0.5, 0.5, 0.5 : 0, 0, 1 : 0.01\nend\n");
  try_input(log,
            "a disc that leaves the domain",
            cube + planar + "disc: 0.5, 0.5, 0.5 : 0, 0, 1 : 0.6\nend\n");
  try_input(log,
            "a rectangle whose axis lies along its normal",
            cube + planar +
              "rectangle: 0.5, 0.5, 0.5 : 0, 0, 1 : 0, 0, 3 : 0.1, 0.1\nend\n");
  try_input(log,
            "an unknown planar shape",
            cube + planar + "ellipse: 0.5, 0.5, 0.5 : 0, 0, 1 : 0.1\nend\n");
  try_input(log,
            "a disc outside the PD zone",
            cube + planar +
              "disc: 0.5, 0.5, 0.525 : 0, 0, 1 : 0.2\nend\n"
              "subsection Peridynamics\n set PD zone = 0.2, 0.2, 0.3 : 0.8, "
              "0.8, 0.7\nend\n" +
              hole_pressure);
  try_input(log,
            "a penny under pressure in a PD zone (valid)",
            cube + planar +
              "disc: 0.5, 0.5, 0.525 : 0, 0, 1 : 0.2\nend\n"
              "subsection Peridynamics\n set PD zone = 0.1, 0.1, 0.3 : 0.9, "
              "0.9, 0.7\nend\n"
              "subsection Verification\n set Exact solution = penny\n set "
              "Check times = 1\nend\n" +
              hole_pressure);
  try_input(log,
            "the penny check on a disc on a node layer",
            cube + planar +
              "disc: 0.5, 0.5, 0.5 : 0, 0, 1 : 0.2\nend\n"
              "subsection Verification\n set Exact solution = penny\n set "
              "Check times = 1\nend\n" +
              hole_pressure);
  try_input(log,
            "adaptive steps with a refined time step",
            "subsection Time\n set Step control = adaptive\n set Refined "
            "time step = 0.001\n set Refine after = 0.5\nend\n");
  try_input(log,
            "adaptive steps with a minimum above the first step",
            "subsection Time\n set Step control = adaptive\n set Time step "
            "= 0.01\n set Minimum time step = 0.1\nend\n");
  try_input(log,
            "adaptive steps with a maximum below the first step",
            "subsection Time\n set Step control = adaptive\n set Time step "
            "= 0.01\n set Maximum time step = 0.001\nend\n");
  try_input(log,
            "adaptive steps with a tolerance of 0",
            "subsection Time\n set Step control = adaptive\n set Step "
            "tolerance = 0\nend\n");
  try_input(
    log,
    "a valid scene",
    "subsection Cracks\n set Initial cracks = 0.2, 0.505 : 0.8, 0.505\nend\n");
}
