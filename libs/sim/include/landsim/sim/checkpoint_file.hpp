#pragma once
// One service's state at a checkpoint (docs/runtime.md "Checkpoint and resume"): a text file of named fields, one
// line each, read back in the order written. Every double is written exactly (hexfloat, "%a"), so a restored state
// is bit for bit the saved one. The file appears whole or not at all: written to a temporary beside it, flushed to
// the disk and renamed.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace landsim::sim {

class CheckpointOut {
 public:
  explicit CheckpointOut(std::string path);  // throws std::runtime_error naming the file
  ~CheckpointOut();
  CheckpointOut(const CheckpointOut&) = delete;
  CheckpointOut& operator=(const CheckpointOut&) = delete;

  void integer(const std::string& name, long long value);
  void number(const std::string& name, double value);
  void numbers(const std::string& name, const double* values, int n);
  void text(const std::string& name, const std::string& value);  // the rest of the line (line breaks become spaces)
  void optional_number(const std::string& name, const std::optional<double>& value);
  // Flushed, synced and renamed into place; throws naming the file when a write failed.
  void commit();

 private:
  void line(const std::string& name, const std::string& rest);
  std::string path_, temporary_;
  std::FILE* file_;
  bool failed_ = false;
};

// Reads a file of CheckpointOut; every getter takes the next line and checks its name: a file that does not hold
// what is asked is an InputError naming file, line and field.
class CheckpointIn {
 public:
  explicit CheckpointIn(const std::string& path);
  long long integer(const std::string& name);
  double number(const std::string& name);
  void numbers(const std::string& name, double* values, int n);
  std::string text(const std::string& name);
  std::optional<double> optional_number(const std::string& name);
  const std::string& path() const { return path_; }

 private:
  std::vector<std::string> words(const std::string& name, int n);  // the next line's values (n < 0: any number)
  double parse(const std::string& word, const std::string& name) const;
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

}  // namespace landsim::sim
