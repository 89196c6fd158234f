#include <hfpd/material_parameters.h>
#include <hfpd/selection_parameter.h>

namespace hfpd
{
  using dealii::Patterns::Double;

  namespace
  {
    const SelectionNames<StorageModel> storage_model_names =
      {{StorageModel::biot, "biot"}, {StorageModel::given, "given"}};
  } // namespace

  const std::string &
  name_of(const StorageModel model)
  {
    return name_in(storage_model_names, model);
  }

  void
  MaterialParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.add_parameter("Fracture energy Gc",
                      fracture_energy,
                      "Critical energy release rate [J/m^2]; gives the "
                      "critical stretch unless 'Solid/Critical stretch s_c' "
                      "is set.",
                      Double(0));
    prm.add_parameter("Young's modulus E",
                      youngs_modulus,
                      "Drained Young's modulus of the skeleton [Pa].",
                      Double(1e-12));
    prm.add_parameter("Poisson's ratio nu",
                      poissons_ratio,
                      "Drained Poisson's ratio of the skeleton [-].",
                      Double(-0.999, 0.4999));
    prm.add_parameter("Biot coefficient alpha",
                      biot_coefficient,
                      "Biot coefficient of the reservoir alpha_r [-].",
                      Double(0, 1));
    prm.add_parameter("Porosity n_r",
                      porosity,
                      "Porosity of the reservoir [-].",
                      Double(0, 1));
    prm.add_parameter("Permeability k_r",
                      permeability,
                      "Intrinsic permeability of the reservoir [m^2].",
                      Double(0));
    prm.add_parameter("Fluid bulk modulus K_w",
                      fluid_bulk_modulus,
                      "Bulk modulus of the pore fluid [Pa].",
                      Double(1e-12));
    prm.add_parameter("Fluid viscosity mu_w",
                      fluid_viscosity,
                      "Dynamic viscosity of the pore fluid [Pa s].",
                      Double(1e-15));
    add_selection(
      prm,
      "Storage model",
      storage_model,
      "'biot': s_r = (alpha - n_r)/K_s + n_r/K_w with the grain modulus "
      "K_s = K/(1 - alpha), K = E/(3(1 - 2 nu)) the drained bulk modulus "
      "(paper Eq. 2.2.2 with erratum E8); 'given': s_r is the entry "
      "'Storage coefficient s_r'.",
      storage_model_names);
    prm.add_parameter("Storage coefficient s_r",
                      storage_coefficient,
                      "Storage coefficient of the reservoir [1/Pa], used "
                      "when 'Storage model = given'.",
                      Double(0));
    prm.leave_subsection();
  }
} // namespace hfpd
