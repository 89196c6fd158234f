#include <hfpd/errors.h>
#include <hfpd/output/output_parameters.h>
#include <hfpd/selection_parameter.h>

#include <cmath>
#include <sstream>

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
    prm.add_parameter(
      "Checkpoint interval",
      checkpoint_interval,
      "'none', 'N steps' or 'T s' (seconds of wall time): how often the "
      "run writes checkpoint.bin into the output folder, the whole state "
      "from which 'hfpd SCENE.prm --resume' continues. SIGINT and SIGTERM "
      "write one too. A checkpoint restarts the run in memory from what it "
      "wrote, so that a resumed run repeats the uninterrupted one exactly.",
      Anything());
    prm.leave_subsection();
  }

  CheckpointInterval
  CheckpointInterval::parse(const std::string &text)
  {
    CheckpointInterval interval;
    std::istringstream in(text);
    double             number = 0;
    std::string        unit, rest;
    if (text == "none")
      return interval;
    if ((in >> number) && (in >> unit) && !(in >> rest) && number > 0)
      {
        if (unit == "steps" || unit == "step")
          {
            if (number == std::floor(number) && number < 4e9)
              {
                interval.steps = static_cast<unsigned int>(number);
                return interval;
              }
          }
        else if (unit == "s" && std::isfinite(number))
          {
            interval.seconds = number;
            return interval;
          }
      }
    throw InputError("entry 'Output/Checkpoint interval' = '" + text +
                     "': give 'none', a whole number of steps ('10 steps') "
                     "or seconds of wall time ('600 s').");
  }
} // namespace hfpd
