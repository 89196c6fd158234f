// hfpd: all parameters of a run, one member per subsection of the .prm file.
//
// Each subsection's struct lives beside the class that reads it and binds
// its entries to its members with ParameterHandler::add_parameter(); this
// aggregate binds them all, reads the file and prints the documentation.
#ifndef hfpd_parameters_h
#define hfpd_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <hfpd/coupled/fluid_driven_parameters.h>
#include <hfpd/coupling/fracture_flow_parameters.h>
#include <hfpd/errors.h>
#include <hfpd/flow/flow_parameters.h>
#include <hfpd/material_parameters.h>
#include <hfpd/output/output_parameters.h>
#include <hfpd/peridynamics/solid_parameters.h>
#include <hfpd/pressure_driven_parameters.h>
#include <hfpd/scene_parameters.h>
#include <hfpd/step_control_parameters.h>
#include <hfpd/verification/verification_parameters.h>

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace hfpd
{
  using dealii::ParameterHandler;

  struct Parameters
  {
    Parameters() = default;
    /// The handler that read a Parameters object keeps references to its
    /// members; a copy would silently stop following it.
    Parameters(const Parameters &) = delete;
    Parameters &
    operator=(const Parameters &) = delete;

    unsigned int             dimension = 2;
    SceneParameters          scene;
    GeometryParameters       geometry;
    CrackParameters          cracks;
    PeridynamicParameters    peridynamics;
    MaterialParameters       material;
    FractureFlowParameters   fracture;
    FlowBoundaryParameters   flow_boundary;
    SolidBoundaryParameters  solid_boundary;
    SolidParameters          solid;
    PressureDrivenParameters pressure_driven;
    FluidDrivenParameters    fluid_driven;
    InjectionParameters      injection;
    FlowParameters           flow;
    TimeParameters           time;
    StepControlParameters    step_control;
    LinearSolverParameters   linear_solver;
    OutputParameters         output;
    VerificationParameters   verification;

    /// Declare every entry in @p prm, with the current values as defaults,
    /// and bind it to its member. @p prm must not outlive this object.
    void
    add_parameters(ParameterHandler &prm);

    /// Declare everything, read @p filename and parse it, then apply the
    /// command-line @p overrides ("Subsection/Entry = value", in order:
    /// apply_override()). Any unknown entry, malformed or out-of-range value
    /// throws InputError naming the file and line or the override, the
    /// entry, the value and the allowed pattern.
    void
    read(ParameterHandler               &prm,
         const std::string              &filename,
         const std::vector<std::string> &overrides = {});

    /// Print every declared entry with its documentation, default and
    /// allowed values, in .prm syntax (hfpd --print-parameters).
    static void
    print_documented(ParameterHandler &prm, std::ostream &out);

    /// Every entry of @p prm as "Subsection/Entry" to its value.
    static std::map<std::string, std::string>
    entries(const ParameterHandler &prm);

    /// The same from text (used by the tests).
    void
    read_from_string(ParameterHandler  &prm,
                     const std::string &text,
                     const std::string &name = "input");
  };
} // namespace hfpd

#endif
