// hfpd: the "Output" subsection: what a run writes to the screen and to its
// output folder.
#ifndef hfpd_output_output_parameters_h
#define hfpd_output_output_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace hfpd
{
  using dealii::ParameterHandler;

  /// What a run prints while it goes.
  enum class ScreenOutput
  {
    progress,
    quiet
  };

  /// When a run writes a checkpoint ('Output/Checkpoint interval'):
  /// every @p steps steps, or once @p seconds of wall time have passed
  /// since the last (both 0: never).
  struct CheckpointInterval
  {
    unsigned int steps   = 0;
    double       seconds = 0;

    /// "none", "N steps" or "T s"; throws InputError naming the entry.
    static CheckpointInterval
    parse(const std::string &text);
  };

  struct OutputParameters
  {
    ScreenOutput        screen    = ScreenOutput::progress;
    bool                write_vtu = true;
    unsigned int        interval  = 10;
    bool                timing    = false;
    std::string         probe_points;
    std::string         sample_lines;
    std::vector<double> sample_times;
    std::string         checkpoint_interval = "none";

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
