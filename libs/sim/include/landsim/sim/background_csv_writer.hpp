#pragma once
// An in-process run's frames written on a thread of their own (issue 14, docs/performance.md "In one process"): each row
// is formatted and written while the next frames fly, kBatch samples at a time, and each batch is flushed whole, so
// the file holds whole rows only (csv_writer.hpp). A write that failed on the thread (a full disk) is thrown by the
// next write() that hands a batch over, or by close().
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "landsim/sim/csv_writer.hpp"

namespace landsim::sim {

class BackgroundCsvWriter {
 public:
  explicit BackgroundCsvWriter(const std::string& path);  // throws WriteError if the file cannot be created
  ~BackgroundCsvWriter();  // stops the thread; close() first to know that every row reached the file
  BackgroundCsvWriter(const BackgroundCsvWriter&) = delete;
  BackgroundCsvWriter& operator=(const BackgroundCsvWriter&) = delete;

  void write(const Sample& s);
  void close();  // every row written, the file closed, or WriteError

 private:
  static constexpr std::size_t kBatch = 256;
  void hand_over();  // waits until the thread has written the batch before, then gives it this one
  void run();        // the thread

  CsvWriter csv_;  // the thread's once it runs
  std::vector<Sample> filling_, writing_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool busy_ = false, done_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: it starts once everything above exists
};

}  // namespace landsim::sim
