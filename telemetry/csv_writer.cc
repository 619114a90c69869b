#include "telemetry/csv_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace telemetry {

void CsvWriter::open(const std::string& path, const std::vector<std::string>& columns) {
  close();
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot open for writing");
  path_ = path;
  columns_ = columns.size();
  for (size_t k = 0; k < columns.size(); ++k) std::fprintf(f_, "%s%s", k ? "," : "", columns[k].c_str());
  std::fputc('\n', f_);
  field_ = 0;
}

void closeChecked(std::FILE*& f, const std::string& path) {
  if (!f) return;
  const bool failed = std::ferror(f) != 0;
  const bool closed = std::fclose(f) == 0;
  f = nullptr;
  if (failed || !closed) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
}

void CsvWriter::close() { closeChecked(f_, path_); }

void CsvWriter::sep() {
  if (field_++) std::fputc(',', f_);
}
CsvWriter& CsvWriter::num(double v) {
  sep();
  std::fprintf(f_, "%.17g", v);
  return *this;
}
CsvWriter& CsvWriter::integer(long long v) {
  sep();
  std::fprintf(f_, "%lld", v);
  return *this;
}
CsvWriter& CsvWriter::text(const char* s) {
  sep();
  std::fputs(s, f_);
  return *this;
}
CsvWriter& CsvWriter::empty() {
  sep();
  return *this;
}
void CsvWriter::endRow() {
  if (field_ != columns_)
    throw std::logic_error(path_ + ": row has " + std::to_string(field_) + " fields, header " +
                           std::to_string(columns_));
  std::fputc('\n', f_);
  field_ = 0;
}

}  // namespace telemetry
