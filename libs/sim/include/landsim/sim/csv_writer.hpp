#pragma once
// Results writing: one row per recorded frame, every double with 17 significant digits (a round trip is exact,
// so two runs compare bit for bit). Only whole rows ever reach the file (a buffer larger than any flush
// interval, flushed by us between rows), so a run that dies keeps every complete row: each row at once
// (the default), or in blocks with flush() for a writer that cannot afford a system call a row. Every write is
// checked (output_file.hpp): a full disk throws WriteError naming the file.
#include <string>

#include "landsim/sim/output_file.hpp"
#include "landsim/sim/runner.hpp"

namespace landsim::sim {

class CsvWriter {
 public:
  // Throws WriteError if the file cannot be created. append: go on after the rows already in the file (a resumed
  // run: docs/runtime.md "Checkpoint and resume"), no header.
  explicit CsvWriter(const std::string& path, bool flush_every_row = true, bool append = false);

  void write(const Sample& s);
  void flush() { file_.flush(); }
  void close() { file_.close(); }
  static std::string header();

 private:
  OutputFile file_;
  bool flush_every_row_;
};

}  // namespace landsim::sim
