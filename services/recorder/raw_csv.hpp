#pragma once
// landsim-recorder's raw topic files (vehicle_state.csv, air_data.csv, …: docs/recording.md), a line a sample.
#include <string>

#include "landsim/sim/csv_row.hpp"
#include "landsim/sim/output_file.hpp"

namespace landsim::services {

// A raw topic file: one line per sample. Lines collect in a buffer far larger than what arrives between two
// flushes, and are flushed after each batch: only whole lines reach the file, so a run that dies keeps every
// complete line, without a system call a line. Every write is checked (sim::OutputFile throws sim::WriteError).
class RawCsv {
 public:
  // append: go on after the lines already in the file (a resumed run), no header.
  RawCsv(const std::string& path, const std::string& header, bool append = false) : f_(path, append) {
    if (!append) f_.put(header + "\n");
    f_.flush();
  }
  const std::string& path() const { return f_.path(); }
  template <class... A>
  void line(const char* fmt, A... a) {
    f_.print(fmt, a...);
    f_.put('\n');
  }
  // A row of numbers and bounded names (sim::CsvRow: the shortest digits that read back to each double).
  void line(sim::CsvRow& row) { f_.put(row.line()); }
  void flush() { f_.flush(); }
  void close() { f_.close(); }

 private:
  sim::OutputFile f_;
};

// An empty text field as "none" (no autoland mode; the trim point's state has no source): a CSV row never ends in
// an empty field.
template <class Text>
const char* or_none(const Text& t) {
  return t.size() ? t.c_str() : "none";
}

}  // namespace landsim::services
