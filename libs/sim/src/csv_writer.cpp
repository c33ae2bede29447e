#include "landsim/sim/csv_writer.hpp"

#include <charconv>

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
  h += ",wind_x,wind_y,wind_z,density,alpha,beta,airspeed,ny,gear_height,climb_rate";
  return h;
}

// One row formatted in place by std::to_chars, the shortest text that reads back to the same double ([charconv.to.chars]),
// many times faster than printf's %.17g (issue 14: the row cost more than the frame).
void CsvWriter::write(const Sample& s) {
  char row[1024];  // 28 numbers of at most 24 characters and their commas
  char* p = row;
  char* const end = row + sizeof row;
  p = std::to_chars(p, end, s.step).ptr;
  const auto number = [&](double v) {
    *p++ = ',';
    p = std::to_chars(p, end, v).ptr;
  };
  number(s.t);
  for (int i = 0; i < kStateSize; ++i) number(s.x[i]);
  for (int i = 0; i < kControlSize; ++i) number(s.u[i]);
  for (double v : {s.air.wind.x(), s.air.wind.y(), s.air.wind.z(), s.air.density, s.alpha, s.beta, s.airspeed,
                   s.normal_load_factor, s.gear_height, s.climb_rate})
    number(v);
  *p++ = '\n';
  const auto length = static_cast<std::size_t>(p - row);
  file_.put(std::string_view(row, length));
  waiting_ += length;
  if (flushes_itself_ && waiting_ >= kFlushBytes) flush();
}

}  // namespace landsim::sim
