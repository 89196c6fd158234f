// hfpd: a CSV file written by rank 0, flushed row by row so that a run that
// stops early leaves every completed row on disk.
#ifndef hfpd_csv_file_h
#define hfpd_csv_file_h

#include <fstream>
#include <string>
#include <vector>

namespace hfpd
{
  class CsvFile
  {
  public:
    CsvFile() = default;
    /// Open @p path (only where @p write is true, i.e. on rank 0) and write
    /// the header line.
    void
    open(const std::string &path, const std::string &header, const bool write);
    void
    row(const std::vector<double> &values);
    /// A row that starts with a text field (e.g. the quantity's name).
    void
    row(const std::string &label, const std::vector<double> &values);

  private:
    std::ofstream file;
  };
} // namespace hfpd

#endif
