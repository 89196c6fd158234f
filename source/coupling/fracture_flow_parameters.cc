#include <hfpd/coupling/fracture_flow_parameters.h>
#include <hfpd/plugin_registry.h>
#include <hfpd/selection_parameter.h>

namespace hfpd
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Selection;

  void
  FractureFlowParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Fracture flow");
    prm.add_parameter(
      "Permeability law",
      permeability_law,
      "Fracture permeability from the aperture a. 'cubic law': k_f = a^2/12 "
      "(paper Eq. 2.2.8); 'cubic law per element width': k_f = a^3/(12 h), "
      "which keeps the transmissivity of a crack smeared over an element of "
      "width h at a^3/12.",
      Selection(registered_selection("permeability law")));
    prm.add_parameter("Aperture a",
                      aperture,
                      "Crack aperture used by the permeability law [m]; with "
                      "'Aperture model = from bonds', the smallest aperture "
                      "an element gets (the hydraulic aperture of a closed "
                      "crack).",
                      Double(0));
    add_selection(
      prm,
      "Aperture model",
      aperture_model,
      "'given': every element uses 'Aperture a'. 'from bonds': paper "
      "Algorithm 1, each step: a node's aperture is the mean of "
      "a_ij = |xi|^d cos(beta) - |xi|^o over its broken bonds with stretch "
      ">= s_c and a_ij >= 0, an element's the mean of its nodes' (at least "
      "'Aperture a'). Needs a moving skeleton (not 'flow only').",
      SelectionNames<ApertureModel>{{ApertureModel::given, "given"},
                                    {ApertureModel::from_bonds, "from bonds"}});
    prm.add_parameter(
      "Hole permeability",
      hole_permeability,
      "Permeability of the cells that reach into a hole "
      "('Geometry/Holes') [m^2]: they hold its fluid, so high enough that the hole's "
      "pressure is one over a step (its diffusion time a^2 mu S/k far below "
      "the step, S the fluid's and the fixed-stress storage), but not so "
      "high that the flow's CG loses precision against a tight rock (on "
      "prm/wellbore_injection.prm 1e-10 does; 1e-14 leaves the wall's "
      "pressure 10 % below the centre's). Their storage is f/K_w + (1 - f) "
      "s_r, f the cell's share in the hole, and their Biot coefficient 1.",
      Double(0));
    prm.add_parameter("Damage threshold c1",
                      c1,
                      "Elements with damage <= c1 are reservoir (paper "
                      "Sect. 2.2).",
                      Double(0, 1));
    prm.add_parameter("Damage threshold c2",
                      c2,
                      "Elements with damage >= c2 are fracture; in between "
                      "they are transition (properties interpolated linearly, "
                      "Eq. 2.2.6). Must exceed c1.",
                      Double(0, 1));
    add_selection(
      prm,
      "Crack volume coupling",
      crack_volume_coupling,
      "'opening': the fracture zone's Biot coefficient is 1 (the transition "
      "zone's interpolated from the rock's alpha_r), so the fluid content of "
      "a cell the crack runs through follows the crack's opening, "
      "int div(du) over the cell, in the fluid's mass balance. 'none "
      "(paper)': the paper's choice after its Eq. 3.1.9, no volumetric "
      "coupling in fracture-zone cells; the crack's opening then takes no "
      "fluid, which is the paper's Ex. 5 and 6 as published. 'cut cells': "
      "the Biot coefficient is 1 in the cells a crack cuts (a bond between "
      "two of the cell's vertices is broken) and the rock's alpha_r in every "
      "other cell, whatever its zone: one layer of cells whose faces are the "
      "crack's, which the zones do not give in 3D (a planar crack's fracture "
      "zone stops short of its edge, and its transition cells count the "
      "rock's compression beside it). A cut cell conducts and stores as the "
      "fracture zone does (the permeability law at its aperture), so that "
      "the fluid reaches the volume it counts. Each way the fluid pushes the crack "
      "faces with its full pressure (the PD pore force on broken bonds).",
      SelectionNames<CrackVolumeCoupling>{
        {CrackVolumeCoupling::opening, "opening"},
        {CrackVolumeCoupling::cut_cells, "cut cells"},
        {CrackVolumeCoupling::none, "none (paper)"}});
    prm.leave_subsection();
  }
} // namespace hfpd
