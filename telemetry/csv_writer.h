#pragma once
// A CSV file with a header row; numbers printed with %.17g so that they read back exactly
// and two identical runs give byte-identical files.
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
  ~CsvWriter() {
    if (f_) std::fclose(f_);  // (an unwinding run: its error is already on its way)
  }

  // Throws std::runtime_error naming the file when it cannot be opened.
  void open(const std::string& path, const std::vector<std::string>& columns);
  // Throws std::runtime_error naming the file when any of it could not be written.
  void close();

  CsvWriter& num(double v);
  CsvWriter& integer(long long v);
  CsvWriter& text(const char* s);
  CsvWriter& empty();
  void endRow();

 private:
  void sep();
  std::FILE* f_ = nullptr;
  std::string path_;
  size_t columns_ = 0, field_ = 0;
};

}  // namespace telemetry
