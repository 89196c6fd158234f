// hfpd: the parameters of a scene, one struct per subsection of the .prm file.
//
// Each struct declares its entries (with documentation, default and allowed
// range through deal.II's Patterns) and parses them back. Geometric entries
// (points, segments) are kept as text here and turned into points by
// Scene<dim>, which knows the dimension and validates them against the domain.
#ifndef hfpd_parameters_h
#define hfpd_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <hfpd/errors.h>

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace hfpd
{
  using dealii::ParameterHandler;

  struct SceneParameters
  {
    std::string kind;
    std::string output_directory;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct GeometryParameters
  {
    std::string lower_left;
    std::string upper_right;
    double      grid_spacing;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct CrackParameters
  {
    std::string initial_cracks;
    std::string natural_cracks;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct PeridynamicParameters
  {
    double      horizon_ratio;
    std::string volume_correction; // "none" or "partial volume"

    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  /// Material properties, named as in the paper's tables.
  struct MaterialParameters
  {
    double      fracture_energy;
    double      youngs_modulus;
    double      poissons_ratio;
    double      biot_coefficient;
    double      porosity;
    double      permeability;
    double      fluid_bulk_modulus;
    double      fluid_viscosity;
    std::string storage_model;
    double      storage_coefficient;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct FractureFlowParameters
  {
    std::string permeability_law;
    double      aperture;
    std::string aperture_model;
    double      c1;
    double      c2;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  /// Flow condition on one side of the box.
  struct SideFlowCondition
  {
    std::string type;       // "flux" or "pressure"
    std::string expression; // function of x, y, (z,) t
  };

  struct FlowBoundaryParameters
  {
    static constexpr std::array<const char *, 6> side_names = {
      {"Left", "Right", "Bottom", "Top", "Front", "Back"}};
    std::array<SideFlowCondition, 6> sides;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  /// Solid condition on one side of the box.
  struct SideSolidCondition
  {
    std::string type;       // free, fixed, roller, displacement, traction
    std::string expression; // dim components separated by ';'
  };

  struct SolidBoundaryParameters
  {
    std::array<SideSolidCondition, 6> sides;
    double                            layer_thickness;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  /// The peridynamic solid: failure, loads and the quasi-static solver.
  struct SolidParameters
  {
    double       critical_stretch; // 0: from Gc
    std::string  body_force;
    std::string  solver;
    std::string  newton_operator;
    std::string  multigrid_aggregation; // "smoothed" or "plain"
    std::string  pore_pressure_force;
    double       residual_tolerance;
    unsigned int max_newton_iterations;
    unsigned int max_adr_iterations;
    unsigned int max_cascade_rounds;
    double       detach_damage;
    unsigned int max_cg_iterations;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  /// The 'pressure driven' scene kind (paper Sect. 4.3).
  struct PressureDrivenParameters
  {
    std::string crack_pressure; // function of t
    bool        two_way;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct FluidDrivenParameters
  {
    std::string  coupling_scheme; // staggered | fixed stress
    double       tolerance;
    unsigned int max_iterations;
    double       inner_solid_reduction; // 0: each inner solve to tolerance
    bool         extrapolate;           // initial guess 2 x^n - x^{n-1}

    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct InjectionParameters
  {
    std::string points;
    std::string rates;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct TimeParameters
  {
    double      end_time;
    double      time_step;
    double      refined_time_step;
    double      refine_after;
    double      theta;
    std::string storage_matrix;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct LinearSolverParameters
  {
    std::string  type;
    double       relative_tolerance;
    unsigned int max_iterations;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct OutputParameters
  {
    std::string         screen;
    bool                write_vtu;
    unsigned int        interval;
    bool                timing;
    std::string         probe_points;
    std::string         sample_lines;
    std::vector<double> sample_times;
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct VerificationParameters
  {
    std::string         exact_solution;
    double              reference_pressure;
    std::vector<double> dimensionless_times;
    std::vector<double> check_times;
    unsigned int        n_points;
    double              tolerance;
    std::string         remote_stress; // function of t; empty: crack pressure
    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);
  };

  struct Parameters
  {
    unsigned int           dimension;
    SceneParameters        scene;
    GeometryParameters     geometry;
    CrackParameters        cracks;
    PeridynamicParameters  peridynamics;
    MaterialParameters     material;
    FractureFlowParameters fracture;
    FlowBoundaryParameters   flow_boundary;
    SolidBoundaryParameters  solid_boundary;
    SolidParameters          solid;
    PressureDrivenParameters pressure_driven;
    FluidDrivenParameters    fluid_driven;
    InjectionParameters      injection;
    TimeParameters         time;
    LinearSolverParameters linear_solver;
    OutputParameters       output;
    VerificationParameters verification;

    static void
    declare(ParameterHandler &prm);
    void
    parse(ParameterHandler &prm);

    /// Declare everything, read @p filename and parse it. Any unknown entry,
    /// malformed or out-of-range value throws InputError naming the file,
    /// the line, the entry, the value and the allowed pattern.
    void
    read(ParameterHandler &prm, const std::string &filename);
    /// Print every declared entry with its documentation, default and
    /// allowed values, in .prm syntax (hfpd --print-parameters).
    static void
    print_documented(ParameterHandler &prm, std::ostream &out);

    /// The same from text (used by the tests).
    void
    read_from_string(ParameterHandler  &prm,
                     const std::string &text,
                     const std::string &name = "input");
  };

  /// The scene kinds hfpd knows; later issues add to this list.
  const std::vector<std::string> &
  scene_kinds();
} // namespace hfpd

#endif
