#include "landsim/sim/checkpoint_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "landsim/sim/input_error.hpp"

namespace landsim::sim {

namespace {

std::string exact(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

}  // namespace

CheckpointOut::CheckpointOut(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp"), file_(std::fopen(temporary_.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot create '" + temporary_ + "': " + std::strerror(errno));
}

CheckpointOut::~CheckpointOut() {
  if (file_) {
    std::fclose(file_);
    std::remove(temporary_.c_str());
  }
}

void CheckpointOut::line(const std::string& name, const std::string& rest) {
  if (std::fprintf(file_, "%s %s\n", name.c_str(), rest.c_str()) < 0) failed_ = true;
}

void CheckpointOut::integer(const std::string& name, long long value) { line(name, std::to_string(value)); }

void CheckpointOut::number(const std::string& name, double value) { line(name, exact(value)); }

void CheckpointOut::numbers(const std::string& name, const double* values, int n) {
  std::string rest;
  for (int i = 0; i < n; ++i) rest += (i ? " " : "") + exact(values[i]);
  line(name, rest);
}

void CheckpointOut::text(const std::string& name, const std::string& value) {
  std::string v = value;
  for (char& c : v)
    if (c == '\n' || c == '\r') c = ' ';
  line(name, v);
}

void CheckpointOut::optional_number(const std::string& name, const std::optional<double>& value) {
  line(name, value ? exact(*value) : "none");
}

void CheckpointOut::commit() {
  const bool written = !failed_ && std::fflush(file_) == 0 && fsync(fileno(file_)) == 0;
  const int error = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) {
    std::remove(temporary_.c_str());
    throw std::runtime_error("cannot write '" + temporary_ + "': " + std::strerror(error));
  }
  std::filesystem::rename(temporary_, path_);
}

CheckpointIn::CheckpointIn(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot read the checkpoint file");
  for (std::string l; std::getline(in, l);) lines_.push_back(l);
}

std::vector<std::string> CheckpointIn::words(const std::string& name, int n) {
  const int line = static_cast<int>(next_) + 1;
  if (next_ >= lines_.size()) throw InputError(path_, line, name, "missing (the file ends)");
  std::istringstream in(lines_[next_++]);
  std::string first;
  in >> first;
  if (first != name) throw InputError(path_, line, name, "expected here, found '" + first + "'");
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  if (n >= 0 && static_cast<int>(out.size()) != n)
    throw InputError(path_, line, name, std::to_string(n) + " values expected, found " + std::to_string(out.size()));
  return out;
}

double CheckpointIn::parse(const std::string& word, const std::string& name) const {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0')
    throw InputError(path_, static_cast<int>(next_), name, "'" + word + "' is not a number");
  return v;
}

long long CheckpointIn::integer(const std::string& name) {
  const std::string w = words(name, 1).front();
  char* end = nullptr;
  const long long v = std::strtoll(w.c_str(), &end, 10);
  if (end == w.c_str() || *end != '\0')
    throw InputError(path_, static_cast<int>(next_), name, "'" + w + "' is not an integer");
  return v;
}

double CheckpointIn::number(const std::string& name) { return parse(words(name, 1).front(), name); }

void CheckpointIn::numbers(const std::string& name, double* values, int n) {
  const auto w = words(name, n);
  for (int i = 0; i < n; ++i) values[i] = parse(w[i], name);
}

std::string CheckpointIn::text(const std::string& name) {
  const int line = static_cast<int>(next_) + 1;
  if (next_ >= lines_.size()) throw InputError(path_, line, name, "missing (the file ends)");
  const std::string& l = lines_[next_];
  if (l.compare(0, name.size() + 1, name + " ") != 0)
    throw InputError(path_, line, name, "expected here, found '" + l.substr(0, l.find(' ')) + "'");
  ++next_;
  return l.substr(name.size() + 1);
}

std::optional<double> CheckpointIn::optional_number(const std::string& name) {
  const std::string w = words(name, 1).front();
  if (w == "none") return std::nullopt;
  return parse(w, name);
}

}  // namespace landsim::sim
