#include "launch.hpp"

#include <algorithm>
#include <filesystem>

#include "landsim/dds/security.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

using landsim::dds::Role;

std::string service_path(const std::string& name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / ("landsim-" + name)).string();
}

namespace {

std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-+=/.,:@%") ==
                        std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string service_names(const std::vector<Role>& roles) {
  std::string out;
  for (Role r : roles) out += (out.empty() ? "" : ", ") + std::string(landsim::dds::role_name(r));
  return out;
}

}  // namespace

std::string Launch::command_line() const {
  std::string line = shell_word(program);
  for (const auto& a : args) line += " " + shell_word(a);
  return line;
}

std::vector<Launch> launches(const landsim::dds::Topology& run, const std::vector<Role>& elsewhere, int domain,
                             const std::string& scenario, const std::string& out, const std::string& run_id,
                             const std::string& secure) {
  std::vector<Launch> all;
  for (Role role : run.services()) {
    const std::string name = landsim::dds::role_name(role);
    Launch l{role, std::find(elsewhere.begin(), elsewhere.end(), role) != elsewhere.end(), service_path(name),
             {"--domain", std::to_string(domain), "--scenario", scenario, "--name", name, "--run", run_id}};
    if (role == Role::recorder) l.args.insert(l.args.end(), {"--out", out});
    if (!secure.empty()) l.args.insert(l.args.end(), {"--secure", secure});
    all.push_back(l);
  }
  return all;
}

void add_replays(std::vector<Launch>& services, const std::vector<std::string>& replays) {
  for (const std::string& r : replays) {
    const auto eq = r.find('=');
    const std::string service = r.substr(0, eq), dir = eq == std::string::npos ? "" : r.substr(eq + 1);
    if (eq == std::string::npos || dir.empty()) throw UsageError("--replay '" + r + "': give SERVICE=RUN_DIR");
    if (service != "ship")
      throw UsageError("--replay " + service + "=…: only the ship's output can stand in from a recording (docs/recording.md)");
    const auto it = std::find_if(services.begin(), services.end(), [](const Launch& l) { return l.role == Role::ship; });
    if (it == services.end()) throw UsageError("--replay ship=…: the scenario has no ship");
    if (!std::filesystem::exists(dir + "/recording.db"))
      throw UsageError("--replay ship=" + dir + ": '" + dir + "' holds no recording (recording.db)");
    it->args.insert(it->args.end(), {"--replay", std::filesystem::absolute(dir).lexically_normal().string()});
  }
}

void check_secure_folder(const landsim::dds::Topology& run, const std::string& secure) {
  try {
    for (Role role : run.roles()) landsim::dds::security_properties({secure, landsim::dds::role_name(role)});
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

std::string names(const std::vector<Launch>& launches, bool elsewhere, const std::string& separator) {
  std::string out;
  for (const Launch& l : launches)
    if (l.elsewhere == elsewhere) out += (out.empty() ? "" : separator) + l.name();
  return out;
}

std::vector<Role> started_elsewhere(const landsim::dds::Topology& run, const std::vector<std::string>& without,
                                    bool attach) {
  const std::vector<Role> services = run.services();
  if (attach) return services;
  std::vector<Role> out;
  for (const std::string& name : without) {
    const auto role = landsim::dds::role_named(name);
    if (!role || *role == Role::orchestrator)
      throw UsageError("--without " + name + ": no such service (the services: " +
                       service_names(landsim::dds::every_service()) + ")");
    if (!run.has(*role))
      throw UsageError("--without " + name + ": this scenario's run has no " + name + " (its services: " +
                       service_names(services) + ")");
    if (std::find(out.begin(), out.end(), *role) == out.end()) out.push_back(*role);
  }
  return out;
}

std::string quoted_names(const std::vector<Role>& roles) {
  std::string out;
  for (std::size_t i = 0; i < roles.size(); ++i)
    out += (i == 0 ? "" : i + 1 == roles.size() ? " or " : ", ") + std::string("'") +
           landsim::dds::role_name(roles[i]) + "'";
  return out;
}

}  // namespace landsim::orchestrator
