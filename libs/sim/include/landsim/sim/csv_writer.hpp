#pragma once
// Results writing: one row per recorded frame, every double with 17 significant digits (a round trip is exact,
// so two runs compare bit for bit). Only whole rows ever reach the file (a buffer larger than any flush
// interval, flushed by us between rows), so a run that dies keeps every complete row: each row at once
// (the default), or in blocks with flush() for a writer that cannot afford a system call a row.
#include <cstdio>
#include <string>
#include <vector>

#include "landsim/sim/runner.hpp"

namespace landsim::sim {

class CsvWriter {
 public:
  // Throws std::runtime_error if the file cannot be created. append: go on after the rows already in the file
  // (a resumed run: docs/runtime.md "Checkpoint and resume"), no header.
  explicit CsvWriter(const std::string& path, bool flush_every_row = true, bool append = false);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void write(const Sample& s);
  void flush();
  static std::string header();

 private:
  std::FILE* file_;
  bool flush_every_row_;
  std::vector<char> buffer_;
};

}  // namespace landsim::sim
