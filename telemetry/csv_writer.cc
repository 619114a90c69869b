#include "telemetry/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "walker/mpc/check.h"

namespace telemetry {

void CsvWriter::open(const std::string& path, const std::vector<std::string>& columns) {
  close();
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot open for writing");
  std::setvbuf(f_, nullptr, _IONBF, 0);  // pending_ is the buffer: whole rows only
  path_ = path;
  columns_ = columns.size();
  pending_.clear();
  pending_.reserve(2 * kFlushAt);
  for (size_t k = 0; k < columns.size(); ++k) {
    if (k) put(",", 1);
    put(columns[k].data(), columns[k].size());
  }
  put("\n", 1);
  field_ = 0;
  flush();
}

void closeChecked(std::FILE*& f, const std::string& path) {
  if (!f) return;
  const bool failed = std::ferror(f) != 0;
  const bool closed = std::fclose(f) == 0;
  f = nullptr;
  if (failed || !closed) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
}

CsvWriter::~CsvWriter() {
  if (!f_) return;
  if (field_ != 0) pending_.resize(pending_.rfind('\n') + 1);  // not the row cut off
  std::fwrite(pending_.data(), 1, pending_.size(), f_);
  std::fclose(f_);
}

void CsvWriter::flush() {
  WALKSIM_CHECK(field_ == 0, path_ + ": flush() within a row");
  if (!f_ || pending_.empty()) return;
  std::fwrite(pending_.data(), 1, pending_.size(), f_);  // a short write sets ferror: close() reports it
  pending_.clear();
}

void CsvWriter::close() {
  field_ = 0;  // (a row cut off by an exception is written as it is)
  flush();
  closeChecked(f_, path_);
}

void CsvWriter::sep() {
  if (field_++) put(",", 1);
}
// std::to_chars: the same text as printf's "%.17g" (the standard defines it so), at a few
// times the speed -- a trace row of a 44-joint robot is hundreds of numbers
CsvWriter& CsvWriter::num(double v) {
  sep();
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 17);
  put(b, static_cast<size_t>(r.ptr - b));
  return *this;
}
CsvWriter& CsvWriter::integer(long long v) {
  sep();
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  put(b, static_cast<size_t>(r.ptr - b));
  return *this;
}
CsvWriter& CsvWriter::text(const char* s) {
  sep();
  put(s, std::strlen(s));
  return *this;
}
CsvWriter& CsvWriter::empty() {
  sep();
  return *this;
}
void CsvWriter::endRow() {
  WALKSIM_CHECK(field_ == columns_, path_ + ": a row of " + std::to_string(field_) + " fields under a header of " +
                                        std::to_string(columns_));
  put("\n", 1);
  field_ = 0;
  if (pending_.size() >= kFlushAt) flush();
}

}  // namespace telemetry
