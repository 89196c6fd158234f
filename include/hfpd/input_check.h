// hfpd: the check of a .prm text's names against the declared entries.
//
// deal.II says that an entry is unknown but not which ones exist; this pass
// over the text says both, with the line and the subsection, before deal.II
// parses the values.
#ifndef hfpd_input_check_h
#define hfpd_input_check_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  /// The entry or subsection name that a key of ParameterHandler's JSON
  /// output stands for (the JSON keys encode every character that is not a
  /// letter or digit as '_' and two hex digits).
  std::string
  demangle_json_key(const std::string &key);

  /// Throw InputError at the first line of @p text (read from @p name) that
  /// enters a subsection or sets an entry that @p prm does not declare,
  /// naming the line, the subsection and the names allowed there, or that
  /// sets an entry a second time. Returns how many entries @p text sets.
  /// Without
  /// @p with_line_numbers the message names only @p name: a text made from
  /// a command-line override has lines the user never wrote.
  unsigned int
  check_names(dealii::ParameterHandler &prm,
              const std::string        &text,
              const std::string        &name,
              const bool                with_line_numbers = true);

  /// The part of a deal.II exception's text that says what is wrong (the
  /// "additional information"), without the source location around it.
  std::string
  message_of(const dealii::ExceptionBase &e);
} // namespace hfpd

#endif
