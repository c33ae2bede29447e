#include "landsim/sim/input_journal.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "landsim/sim/input_error.hpp"

namespace landsim::sim {

namespace {

// One entry: 41 words of 8 bytes — vehicle, step, t, x, flown, wind, density, flags (engaged, ship), the ship with
// its deck motion (ship::write_values).
constexpr int kWords = 3 + kStateSize + kControlSize + 4 + 1 + ship::kShipStateValues;
using Words = double[kWords];

void pack(int vehicle, const ControlInputs& in, Words w) {
  int i = 0;
  const auto integer = [&](long long v) { std::memcpy(&w[i++], &v, 8); };
  integer(vehicle);
  integer(in.step);
  w[i++] = in.t;
  for (int k = 0; k < kStateSize; ++k) w[i++] = in.x[k];
  for (int k = 0; k < kControlSize; ++k) w[i++] = in.flown[k];
  for (int k = 0; k < 3; ++k) w[i++] = in.air.wind[k];
  w[i++] = in.air.density;
  integer((in.engaged ? 1 : 0) | (in.ship ? 2 : 0));
  ship::write_values(in.ship.value_or(ship::ShipState{0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0, 0, {}}),
                     &w[i]);
}

JournalEntry unpack(const Words w) {
  int i = 0;
  const auto integer = [&] {
    long long v;
    std::memcpy(&v, &w[i++], 8);
    return v;
  };
  JournalEntry e;
  e.vehicle = static_cast<int>(integer());
  ControlInputs& in = e.inputs;
  in.step = static_cast<long>(integer());
  in.t = w[i++];
  for (int k = 0; k < kStateSize; ++k) in.x[k] = w[i++];
  for (int k = 0; k < kControlSize; ++k) in.flown[k] = w[i++];
  for (int k = 0; k < 3; ++k) in.air.wind[k] = w[i++];
  in.air.density = w[i++];
  const long long flags = integer();
  in.engaged = flags & 1;
  if (flags & 2) in.ship = ship::ship_state_of(&w[i]);
  return e;
}

}  // namespace

InputJournal::InputJournal(const std::string& path, long keep) : path_(path), length_(keep) {
  if (!std::filesystem::exists(path)) std::fclose(std::fopen(path.c_str(), "w"));
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(keep));
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot open the journal '" + path + "': " + std::strerror(errno));
}

InputJournal::~InputJournal() { std::fclose(file_); }

void InputJournal::append(int vehicle, const ControlInputs& in) {
  Words w;
  pack(vehicle, in, w);
  if (std::fwrite(w, sizeof w, 1, file_) != 1) failed_ = true;
  length_ += static_cast<long>(sizeof w);
}

long InputJournal::flush() {
  if (failed_ || std::fflush(file_) != 0 || fsync(fileno(file_)) != 0)
    throw std::runtime_error("cannot write the journal '" + path_ + "': " + std::strerror(errno));
  return length_;
}

std::vector<JournalEntry> read_journal(const std::string& path, long length) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path, 0, "", "cannot read the journal");
  std::vector<JournalEntry> out;
  Words w;
  for (long at = 0; at < length; at += static_cast<long>(sizeof w)) {
    if (std::fread(w, sizeof w, 1, f) != 1) {
      std::fclose(f);
      throw InputError(path, 0, "", "shorter than the " + std::to_string(length) + " bytes of its checkpoint");
    }
    out.push_back(unpack(w));
  }
  std::fclose(f);
  return out;
}

}  // namespace landsim::sim
