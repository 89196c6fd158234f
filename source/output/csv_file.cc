#include <hfpd/errors.h>
#include <hfpd/output/csv_file.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace hfpd
{
  void
  CsvFile::open(const std::string &path,
                const std::string &header,
                const bool         write,
                const long         resume_size)
  {
    if (!write)
      return;
    if (resume_size >= 0)
      {
        std::error_code error;
        if (std::filesystem::file_size(path, error) <
              std::uintmax_t(resume_size) ||
            error)
          throw InputError("cannot resume: '" + path +
                           "' is shorter than at the checkpoint (" +
                           std::to_string(resume_size) +
                           " bytes); it was changed since.");
        std::filesystem::resize_file(path, resume_size);
        file.open(path, std::ios::app);
        bytes = resume_size;
      }
    else
      file.open(path);
    if (!file)
      throw InputError("cannot write '" + path + "'.");
    if (resume_size < 0)
      write_line(header + '\n');
  }

  void
  CsvFile::write_line(const std::string &line)
  {
    file.write(line.data(), line.size());
    file.flush();
    bytes += line.size();
  }

  void
  CsvFile::row(const std::vector<double> &values)
  {
    if (!file.is_open())
      return;
    std::ostringstream line;
    line << std::setprecision(10);
    for (std::size_t i = 0; i < values.size(); ++i)
      line << (i ? "," : "") << values[i];
    line << '\n';
    write_line(line.str());
  }

  void
  CsvFile::row(const std::string &label, const std::vector<double> &values)
  {
    if (!file.is_open())
      return;
    std::ostringstream line;
    line << std::setprecision(10) << label;
    for (const double v : values)
      line << ',' << v;
    line << '\n';
    write_line(line.str());
  }
} // namespace hfpd
