#pragma once
// Bad input names the file, the line and the field (docs/architecture.md "Behaviour under trouble").
#include <stdexcept>
#include <string>

namespace landsim::sim {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": field '" + field + "': " + message),
        file_(std::move(file)), line_(line), field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace landsim::sim
