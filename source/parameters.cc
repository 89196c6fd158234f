#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <hfpd/input_check.h>
#include <hfpd/parameter_override.h>
#include <hfpd/parameters.h>
#include <hfpd/plugin_registry.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hfpd
{
  void
  Parameters::add_parameters(ParameterHandler &prm)
  {
    prm.add_parameter("Dimension",
                      dimension,
                      "2: plane strain / plane flow; 3: three dimensions.",
                      dealii::Patterns::Integer(2, 3));
    scene.add_parameters(prm);
    geometry.add_parameters(prm);
    cracks.add_parameters(prm);
    peridynamics.add_parameters(prm);
    material.add_parameters(prm);
    fracture.add_parameters(prm);
    flow_boundary.add_parameters(prm);
    solid_boundary.add_parameters(prm);
    solid.add_parameters(prm);
    pressure_driven.add_parameters(prm);
    fluid_driven.add_parameters(prm);
    injection.add_parameters(prm);
    flow.add_parameters(prm);
    time.add_parameters(prm);
    step_control.add_parameters(prm);
    linear_solver.add_parameters(prm);
    output.add_parameters(prm);
    verification.add_parameters(prm);
    // The subsections of scene kinds, checks and laws that declare their
    // own (none of hfpd's; a program's, as in examples/step-5).
    declare_registered_parameters(prm);
  }

  namespace
  {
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
                << indent << "set " << demangle_json_key(key) << " = "
                << node.get<std::string>("value") << "\n\n";
          }
      for (const auto &[key, node] : tree)
        if (!node.get_optional<std::string>("value"))
          {
            out << indent << "subsection " << demangle_json_key(key) << '\n';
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
    void
    collect_entries(const boost::property_tree::ptree  &tree,
                    const std::string                  &path,
                    std::map<std::string, std::string> &entries)
    {
      for (const auto &[key, node] : tree)
        if (const auto value = node.get_optional<std::string>("value"))
          entries[path + demangle_json_key(key)] = *value;
        else
          collect_entries(node, path + demangle_json_key(key) + "/", entries);
    }
  } // namespace

  std::map<std::string, std::string>
  Parameters::entries(const ParameterHandler &prm)
  {
    std::stringstream json;
    prm.print_parameters(json, ParameterHandler::JSON);
    boost::property_tree::ptree tree;
    boost::property_tree::read_json(json, tree);
    std::map<std::string, std::string> result;
    collect_entries(tree, "", result);
    return result;
  }

  void
  Parameters::read(ParameterHandler               &prm,
                   const std::string              &filename,
                   const std::vector<std::string> &overrides)
  {
    add_parameters(prm);
    if (std::filesystem::is_directory(filename))
      throw InputError("'" + filename +
                       "' is a directory; give hfpd a parameter file "
                       "(SCENE.prm).");
    std::ifstream file(filename);
    if (!file)
      throw InputError("cannot open the parameter file '" + filename + "'.");
    std::stringstream text;
    text << file.rdbuf();
    // An empty file (or a file of comments) would run the default scene
    // and write its results as if the user had asked for it.
    if (check_names(prm, text.str(), filename) == 0)
      throw InputError("the parameter file '" + filename +
                       "' sets no entry; hfpd does not run its default scene "
                       "on an empty file. Start from a scene in prm/ or from "
                       "'hfpd --print-parameters'.");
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
    for (const auto &override_text : overrides)
      apply_override(prm, override_text);
  }

  void
  Parameters::read_from_string(ParameterHandler  &prm,
                               const std::string &text,
                               const std::string &name)
  {
    add_parameters(prm);
    check_names(prm, text, name);
    try
      {
        prm.parse_input_from_string(text, name);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError("in parameter file '" + name + "':\n" + message_of(e));
      }
  }
} // namespace hfpd
