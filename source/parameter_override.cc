#include <deal.II/base/utilities.h>

#include <hfpd/errors.h>
#include <hfpd/input_check.h>
#include <hfpd/parameter_override.h>

#include <vector>

namespace hfpd
{
  void
  apply_override(dealii::ParameterHandler &prm,
                 const std::string        &override_text)
  {
    const std::string name   = "--set '" + override_text + "'";
    const auto        equals = override_text.find('=');
    // The file's syntax splits an entry at its first '=': a value (a
    // function such as 'x == 0') may hold more.
    std::vector<std::string> path =
      equals == std::string::npos ?
        std::vector<std::string>() :
        dealii::Utilities::split_string_list(override_text.substr(0, equals),
                                             '/');
    bool malformed = path.empty();
    for (const auto &part : path)
      malformed = malformed || part.empty();
    if (malformed)
      throw InputError(name + ": expected 'Subsection/.../Entry = value'.");
    // As in the file, '#' starts a comment.
    const std::string after_equals = override_text.substr(equals + 1);
    const std::string value =
      dealii::Utilities::trim(after_equals.substr(0, after_equals.find('#')));
    const std::string entry = path.back();
    path.pop_back();

    // The same names check as the file's, on the text the override stands
    // for, so an unknown name gets the same message with the names allowed.
    std::string text;
    for (const auto &subsection : path)
      text += "subsection " + subsection + "\n";
    text += "set " + entry + " = " + value + "\n";
    for (std::size_t i = 0; i < path.size(); ++i)
      text += "end\n";
    check_names(prm, text, name, /*with_line_numbers=*/false);

    for (const auto &subsection : path)
      prm.enter_subsection(subsection);
    try
      {
        // set() checks the value against the entry's pattern and runs the
        // action that add_parameter() bound, as parsing the file does.
        prm.set(entry, value);
      }
    catch (const dealii::ExceptionBase &e)
      {
        for (std::size_t i = 0; i < path.size(); ++i)
          prm.leave_subsection();
        std::string where = "entry '" + entry + "'";
        for (std::size_t i = 0; i < path.size(); ++i)
          where += (i == 0 ? " in subsection '" : "/") + path[i] +
                   (i + 1 == path.size() ? "'" : "");
        throw InputError(name + ": " + where + ": " + message_of(e));
      }
    for (std::size_t i = 0; i < path.size(); ++i)
      prm.leave_subsection();
  }
} // namespace hfpd
