#include "landsim/sim/csv_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace landsim::sim {

CsvWriter::CsvWriter(const std::string& path, bool flush_every_row, bool append)
    : file_(std::fopen(path.c_str(), append ? "a" : "w")), flush_every_row_(flush_every_row), buffer_(4 << 20) {
  if (!file_) throw std::runtime_error("cannot create '" + path + "': " + std::strerror(errno));
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
  if (append) return;
  const std::string h = header() + "\n";
  std::fputs(h.c_str(), file_);
  std::fflush(file_);
}

CsvWriter::~CsvWriter() { std::fclose(file_); }

std::string CsvWriter::header() {
  std::string h = "step,t";
  for (auto n : kStateNames) h.append(",").append(n);
  for (auto n : kControlNames) h.append(",").append(n);
  h += ",wind_x,wind_y,wind_z,density,alpha,beta,airspeed,ny,gear_height,climb_rate";
  return h;
}

void CsvWriter::write(const Sample& s) {
  std::fprintf(file_, "%ld,%.17g", s.step, s.t);
  for (int i = 0; i < kStateSize; ++i) std::fprintf(file_, ",%.17g", s.x[i]);
  for (int i = 0; i < kControlSize; ++i) std::fprintf(file_, ",%.17g", s.u[i]);
  std::fprintf(file_, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.air.wind.x(), s.air.wind.y(),
               s.air.wind.z(), s.air.density, s.alpha, s.beta, s.airspeed, s.normal_load_factor, s.gear_height,
               s.climb_rate);
  if (flush_every_row_) std::fflush(file_);
}

void CsvWriter::flush() { std::fflush(file_); }

}  // namespace landsim::sim
