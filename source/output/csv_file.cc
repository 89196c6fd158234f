#include <hfpd/errors.h>
#include <hfpd/output/csv_file.h>

#include <iomanip>

namespace hfpd
{
  void
  CsvFile::open(const std::string &path,
                const std::string &header,
                const bool         write)
  {
    if (!write)
      return;
    file.open(path);
    if (!file)
      throw InputError("cannot write '" + path + "'.");
    file << header << '\n' << std::setprecision(10);
    file.flush();
  }

  void
  CsvFile::row(const std::vector<double> &values)
  {
    if (!file.is_open())
      return;
    for (std::size_t i = 0; i < values.size(); ++i)
      file << (i ? "," : "") << values[i];
    file << '\n';
    file.flush();
  }

  void
  CsvFile::row(const std::string &label, const std::vector<double> &values)
  {
    if (!file.is_open())
      return;
    file << label;
    for (const double v : values)
      file << ',' << v;
    file << '\n';
    file.flush();
  }
} // namespace hfpd
