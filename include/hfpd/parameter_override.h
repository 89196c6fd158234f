// hfpd: an entry set on the command line, hfpd SCENE.prm --set "A/B/entry =
// value".
//
// A study (scripts/study.py) runs one scene at many settings; an override
// saves writing a .prm file per run, and since it goes into the same
// ParameterHandler after the file, used_parameters.prm records what ran.
#ifndef hfpd_parameter_override_h
#define hfpd_parameter_override_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace hfpd
{
  /// Set one entry of @p prm from @p override_text, written
  /// "Subsection/.../Entry = value" (an entry of the top level without a
  /// subsection), after the file has been parsed and before the parameters
  /// are used. The names are checked as the file's are (check_names) and the
  /// value against the entry's pattern; a bad override throws InputError
  /// naming it, what is wrong and what is allowed.
  void
  apply_override(dealii::ParameterHandler &prm,
                 const std::string        &override_text);
} // namespace hfpd

#endif
