#include "landsim/sim/csv_writer.hpp"

namespace landsim::sim {

CsvWriter::CsvWriter(const std::string& path, bool flush_every_row, bool append)
    : file_(path, append), flush_every_row_(flush_every_row) {
  if (append) return;
  file_.put(header() + "\n");
  file_.flush();
}

std::string CsvWriter::header() {
  std::string h = "step,t";
  for (auto n : kStateNames) h.append(",").append(n);
  for (auto n : kControlNames) h.append(",").append(n);
  h += ",wind_x,wind_y,wind_z,density,alpha,beta,airspeed,ny,gear_height,climb_rate";
  return h;
}

void CsvWriter::write(const Sample& s) {
  file_.print("%ld,%.17g", s.step, s.t);
  for (int i = 0; i < kStateSize; ++i) file_.print(",%.17g", s.x[i]);
  for (int i = 0; i < kControlSize; ++i) file_.print(",%.17g", s.u[i]);
  file_.print(",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.air.wind.x(), s.air.wind.y(),
              s.air.wind.z(), s.air.density, s.alpha, s.beta, s.airspeed, s.normal_load_factor, s.gear_height,
              s.climb_rate);
  if (flush_every_row_) file_.flush();
}

}  // namespace landsim::sim
