#pragma once
// Results writing: one row per recorded frame, every double in the fewest digits that read back to it exactly
// (std::to_chars' shortest round trip: two runs compare bit for bit, and a person reads 0.1 where %.17g wrote
// 0.10000000000000001; issue 14). Only whole rows ever reach the file (a buffer larger than any flush
// interval, flushed by us between rows), so a run that dies keeps every complete row: by the writer itself once
// kFlushBytes of whole rows wait (the default: a system call a row cost more than the frame, docs/runtime.md
// "In one process"), or by its owner with flush(). Every write is checked (output_file.hpp): a full disk throws
// WriteError naming the file.
#include <string>

#include "landsim/sim/output_file.hpp"
#include "landsim/sim/vehicle_result.hpp"

namespace landsim::sim {

class CsvWriter {
 public:
  // Throws WriteError if the file cannot be created. append: go on after the rows already in the file (a resumed
  // run: docs/runtime.md "Checkpoint and resume"), no header.
  explicit CsvWriter(const std::string& path, bool flushes_itself = true, bool append = false);
  static constexpr std::size_t kFlushBytes = 64 << 10;  // far below OutputFile's buffer: it never cuts a row

  void write(const Sample& s);
  void flush() {
    file_.flush();
    waiting_ = 0;
  }
  void close() { file_.close(); }
  static std::string header();

 private:
  OutputFile file_;
  bool flushes_itself_;
  std::size_t waiting_ = 0;  // bytes of rows written since the last flush
};

}  // namespace landsim::sim
