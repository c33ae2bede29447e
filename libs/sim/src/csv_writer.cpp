#include "landsim/sim/csv_writer.hpp"

#include "landsim/sim/csv_row.hpp"

namespace landsim::sim {

CsvWriter::CsvWriter(const std::string& path, bool flushes_itself, bool append)
    : file_(path, append), flushes_itself_(flushes_itself) {
  if (append) return;
  file_.put(header() + "\n");
  file_.flush();
}

std::string CsvWriter::header() {
  std::string h = "step,t";
  for (auto n : kStateNames) h.append(",").append(n);
  for (auto n : kControlNames) h.append(",").append(n);
  h += ",wind_x,wind_y,wind_z,density,alpha,beta,airspeed,ny,gear_height,climb_rate,localizer_ddm,glideslope_ddm";
  return h;
}

// One row formatted in place (csv_row.hpp: std::to_chars' shortest round trip).
void CsvWriter::write(const Sample& s) {
  CsvRow row;
  row.number(s.step).number(s.t);
  for (int i = 0; i < kStateSize; ++i) row.number(s.x[i]);
  for (int i = 0; i < kControlSize; ++i) row.number(s.u[i]);
  for (double v : {s.air.wind.x(), s.air.wind.y(), s.air.wind.z(), s.air.density, s.alpha, s.beta, s.airspeed,
                   s.normal_load_factor, s.gear_height, s.climb_rate, s.localizer_ddm, s.glideslope_ddm})
    row.number(v);
  const std::string_view line = row.line();
  file_.put(line);
  waiting_ += line.size();
  if (flushes_itself_ && waiting_ >= kFlushBytes) flush();
}

}  // namespace landsim::sim
