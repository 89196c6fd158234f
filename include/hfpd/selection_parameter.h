// hfpd: an entry that chooses one of a closed list of names, parsed into an
// enum once, when the file is read.
//
// deal.II 9.4's add_parameter() cannot convert to an enum; add_selection() is
// its counterpart. The pattern is the names joined by '|' in the order given,
// so --print-parameters and the error messages show the same Selection text
// as a declare_entry() with that string would.
#ifndef hfpd_selection_parameter_h
#define hfpd_selection_parameter_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <string>
#include <utility>
#include <vector>

namespace hfpd
{
  /// The .prm name of each value of an enum, in the order of the Selection.
  template <typename Enum>
  using SelectionNames = std::vector<std::pair<Enum, std::string>>;

  /// The .prm name of @p value.
  template <typename Enum>
  const std::string &
  name_in(const SelectionNames<Enum> &names, const Enum value)
  {
    for (const auto &[candidate, name] : names)
      if (candidate == value)
        return name;
    static const std::string unknown = "(unknown)";
    return unknown;
  }

  /// Declare @p entry in the current subsection with the current value of
  /// @p parameter as its default, and set @p parameter whenever the entry is
  /// read. The handler keeps a reference: @p parameter must outlive it.
  template <typename Enum>
  void
  add_selection(dealii::ParameterHandler   &prm,
                const std::string          &entry,
                Enum                       &parameter,
                const std::string          &documentation,
                const SelectionNames<Enum> &names)
  {
    std::string pattern;
    for (const auto &value_and_name : names)
      pattern += (pattern.empty() ? "" : "|") + value_and_name.second;
    prm.declare_entry(entry,
                      name_in(names, parameter),
                      dealii::Patterns::Selection(pattern),
                      documentation);
    // The pattern has matched before an action runs, so one name fits.
    prm.add_action(entry, [&parameter, names](const std::string &text) {
      for (const auto &[value, name] : names)
        if (name == text)
          parameter = value;
    });
  }
} // namespace hfpd

#endif
