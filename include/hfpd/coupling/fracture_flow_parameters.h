// hfpd: the "Fracture flow" subsection that DamagePermeabilityCoupling reads:
// the damage thresholds of the zones and the crack aperture and permeability.
#ifndef hfpd_coupling_fracture_flow_parameters_h
#define hfpd_coupling_fracture_flow_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  using dealii::ParameterHandler;

  /// Where an element's crack aperture comes from.
  enum class ApertureModel
  {
    given,
    from_bonds
  };

  /// Whether the crack's opening enters the fluid's mass balance.
  enum class CrackVolumeCoupling
  {
    opening,
    cut_cells,
    none
  };

  struct FractureFlowParameters
  {
    /// A registered law's name: an open list, so kept by name.
    std::string         permeability_law      = "cubic law";
    double              aperture              = 3e-5;
    ApertureModel       aperture_model        = ApertureModel::given;
    double              c1                    = 0.2;
    double              c2                    = 0.35;
    double              hole_permeability     = 1e-12;
    CrackVolumeCoupling crack_volume_coupling = CrackVolumeCoupling::opening;

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
