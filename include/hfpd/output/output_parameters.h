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

  struct OutputParameters
  {
    ScreenOutput        screen    = ScreenOutput::progress;
    bool                write_vtu = true;
    unsigned int        interval  = 10;
    bool                timing    = false;
    std::string         probe_points;
    std::string         sample_lines;
    std::vector<double> sample_times;

    void
    add_parameters(ParameterHandler &prm);
  };
} // namespace hfpd

#endif
