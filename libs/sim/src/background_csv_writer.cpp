#include "landsim/sim/background_csv_writer.hpp"

namespace landsim::sim {

BackgroundCsvWriter::BackgroundCsvWriter(const std::string& path) : csv_(path, false), thread_([this] { run(); }) {
  filling_.reserve(kBatch);
  writing_.reserve(kBatch);
}

BackgroundCsvWriter::~BackgroundCsvWriter() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void BackgroundCsvWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return busy_ || done_; });
    if (!busy_) return;  // done, nothing handed over
    lock.unlock();
    std::exception_ptr error;
    try {
      for (const Sample& s : writing_) csv_.write(s);
      csv_.flush();
    } catch (...) {
      error = std::current_exception();
    }
    writing_.clear();
    lock.lock();
    if (error && !error_) error_ = error;
    busy_ = false;
    changed_.notify_all();
  }
}

void BackgroundCsvWriter::hand_over() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !busy_; });
  if (error_) std::rethrow_exception(error_);
  filling_.swap(writing_);
  busy_ = true;
  lock.unlock();
  changed_.notify_all();
}

void BackgroundCsvWriter::write(const Sample& s) {
  filling_.push_back(s);
  if (filling_.size() >= kBatch) hand_over();
}

void BackgroundCsvWriter::close() {
  if (!filling_.empty()) hand_over();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !busy_; });
    done_ = true;
  }
  changed_.notify_all();
  thread_.join();
  if (error_) std::rethrow_exception(error_);
  csv_.close();
}

}  // namespace landsim::sim
