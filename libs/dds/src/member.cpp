#include "landsim/dds/member.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace landsim::dds {

namespace {

constexpr const char* kMagic = "landsim/1";

// Field values never hold the separators.
std::string clean(std::string s) {
  std::replace(s.begin(), s.end(), ';', ',');
  std::replace(s.begin(), s.end(), '=', '-');
  return s;
}

}  // namespace

Member Member::me(std::optional<Role> role, const std::string& name, const std::string& run,
                  const std::string& vehicles) {
  Member m;
  m.role = role;
  m.name = name;
  m.run = run;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  m.host = host;
  m.pid = getpid();
  m.since = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
                .count();
  m.vehicles = vehicle_list(vehicles);
  return m;
}

std::vector<unsigned> vehicle_list(const std::string& text) {
  std::vector<unsigned> out;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ','))
    if (!word.empty()) out.push_back(static_cast<unsigned>(std::stoul(word)));
  return out;
}

std::string Member::describe() const {
  return "'" + name + "' (pid " + std::to_string(pid) + " on " + host + ")";
}

std::vector<std::uint8_t> user_data(const Member& m) {
  std::string vehicles;
  for (unsigned v : m.vehicles) vehicles += (vehicles.empty() ? "" : ",") + std::to_string(v);
  const std::string text = std::string(kMagic) + ";role=" + (m.role ? role_name(*m.role) : "") +
                           ";name=" + clean(m.name) + ";run=" + clean(m.run) + ";host=" + clean(m.host) +
                           ";pid=" + std::to_string(m.pid) + ";since=" + std::to_string(m.since) +
                           ";vehicles=" + vehicles;
  return {text.begin(), text.end()};
}

std::optional<Member> member_of(const std::vector<std::uint8_t>& data) {
  const std::string text(data.begin(), data.end());
  std::stringstream in(text);
  std::string field;
  if (!std::getline(in, field, ';') || field != kMagic) return std::nullopt;
  Member m;
  try {
    while (std::getline(in, field, ';')) {
      const auto eq = field.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
      if (key == "role") m.role = role_named(value);
      else if (key == "name") m.name = value;
      else if (key == "run") m.run = value;
      else if (key == "host") m.host = value;
      else if (key == "pid") m.pid = std::stol(value);
      else if (key == "since") m.since = std::stoll(value);
      else if (key == "vehicles") m.vehicles = vehicle_list(value);
    }
  } catch (const std::exception&) {
    return std::nullopt;  // a malformed number: not one of ours
  }
  return m;
}

bool same_run(const Member& a, const Member& b) { return a.run.empty() || b.run.empty() || a.run == b.run; }

bool overlap(const Member& a, const Member& b) {
  if (a.vehicles.empty() || b.vehicles.empty()) return true;
  return std::any_of(a.vehicles.begin(), a.vehicles.end(), [&](unsigned v) {
    return std::find(b.vehicles.begin(), b.vehicles.end(), v) != b.vehicles.end();
  });
}

}  // namespace landsim::dds
