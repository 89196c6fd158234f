#include <hfpd/output/output_parameters.h>
#include <hfpd/selection_parameter.h>

namespace hfpd
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;

  void
  OutputParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    add_selection(prm,
                  "Screen",
                  screen,
                  "'progress': one line per output step; 'quiet': only "
                  "the verification summary (for tests).",
                  SelectionNames<ScreenOutput>{{ScreenOutput::progress,
                                                "progress"},
                                               {ScreenOutput::quiet, "quiet"}});
    prm.add_parameter("Write VTU",
                      write_vtu,
                      "Write VTU/PVTU/PVD files of the mesh fields and the "
                      "PD nodes.",
                      Bool());
    prm.add_parameter("Output interval",
                      interval,
                      "Write VTU files and a progress line every this many "
                      "steps, at the 'Sample times' and at the last step "
                      "('pressure driven': also at every step that breaks "
                      "bonds).",
                      Integer(1));
    prm.add_parameter("Timing",
                      timing,
                      "Print a TimerOutput table (setup, assembly, solve, "
                      "output) at the end.",
                      Bool());
    prm.add_parameter("Probe points",
                      probe_points,
                      "Points separated by ';' where the pressure is written "
                      "to probes.csv every step.",
                      Anything());
    prm.add_parameter("Sample lines",
                      sample_lines,
                      "Lines separated by ';', each 'x1, y1 : x2, y2 : n' "
                      "with n sample points; one CSV per line and sample "
                      "time.",
                      Anything());
    prm.add_parameter("Sample times",
                      sample_times,
                      "Times at which the sample lines are written [s].",
                      List(Double(0)));
    prm.leave_subsection();
  }
} // namespace hfpd
