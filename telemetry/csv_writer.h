#pragma once
// A CSV file with a header row; numbers printed with %.17g so that they read back exactly
// and two identical runs give byte-identical files. Rows reach the file whole: they gather in
// a buffer of whole rows, written in one go when it is full, at flush() and at close(), so that
// a process killed outright (SIGKILL) leaves a file that ends at the end of a row.
#include <cstdio>
#include <string>
#include <vector>

namespace telemetry {

// Closes f (and sets it null); throws std::runtime_error naming `path` if any write to it failed
// (a full disk shows here at the latest).
void closeChecked(std::FILE*& f, const std::string& path);

class CsvWriter {
 public:
  CsvWriter() = default;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  // An unwinding run (its error already on its way): the whole rows gathered still reach the file.
  ~CsvWriter();

  // Throws std::runtime_error naming the file when it cannot be opened.
  void open(const std::string& path, const std::vector<std::string>& columns);
  // Throws std::runtime_error naming the file when any of it could not be written.
  void close();

  CsvWriter& num(double v);
  CsvWriter& integer(long long v);
  CsvWriter& text(const char* s);
  CsvWriter& empty();
  void endRow();
  // Writes the rows so far to the file (footsteps as they land); between rows only.
  void flush();

 private:
  static constexpr size_t kFlushAt = 64 * 1024;  // bytes of whole rows gathered before a write
  void sep();
  void put(const char* s, size_t n) { pending_.append(s, n); }
  std::FILE* f_ = nullptr;
  std::string pending_;  // whole rows, then the row being made (reserved: no allocation per row)
  std::string path_;
  size_t columns_ = 0, field_ = 0;
};

}  // namespace telemetry
