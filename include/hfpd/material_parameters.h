// hfpd: the "Material" subsection: the rock and pore-fluid properties, named
// as in the paper's tables.
#ifndef hfpd_material_parameters_h
#define hfpd_material_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  using dealii::ParameterHandler;

  /// Where the storage coefficient s_r comes from.
  enum class StorageModel
  {
    biot,
    given
  };

  /// The .prm name of @p model, for messages.
  const std::string &
  name_of(StorageModel model);

  struct MaterialParameters
  {
    double       fracture_energy     = 100;
    double       youngs_modulus      = 1e8;
    double       poissons_ratio      = 0.2;
    double       biot_coefficient    = 1;
    double       porosity            = 0.2;
    double       permeability        = 1e-12;
    double       fluid_bulk_modulus  = 2.2e9;
    double       fluid_viscosity     = 1e-3;
    StorageModel storage_model       = StorageModel::biot;
    double       storage_coefficient = 0;

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
