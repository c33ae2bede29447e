#include "optimize_command.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "client.hpp"
#include "launch.hpp"
#include "processes.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

namespace {

using trajopt::Reply;
using trajopt::Request;

double number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw UsageError(where + ": '" + text + "' is not a number");
  return v;  // NaN and inf pass: the service judges them
}

Request build_request(const OptimizeOptions& o) {
  // A name given twice in the file, or twice in --param, is refused (docs/trajopt.md); --param overrides the file.
  std::vector<std::pair<std::string, double>> params;
  const auto set = [&](const std::string& name, double v, std::set<std::string>& given, const std::string& where) {
    if (!given.insert(name).second) throw UsageError(where + ": '" + name + "' given twice");
    for (auto& [n, value] : params)
      if (n == name) return void(value = v);
    params.emplace_back(name, v);
  };
  if (!o.params_file.empty()) {
    YAML::Node file;
    try {
      file = YAML::LoadFile(o.params_file);
    } catch (const YAML::Exception& e) {
      throw UsageError(o.params_file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (!file.IsMap()) throw UsageError(o.params_file + ": expected a map of parameter: value");
    std::set<std::string> in_file;  // yaml-cpp keeps both of a duplicated key
    for (const auto& kv : file) {
      const std::string where = o.params_file + ":" + std::to_string(kv.first.Mark().line + 1);
      if (!kv.first.IsScalar() || !kv.second.IsScalar()) throw UsageError(where + ": expected name: number");
      const std::string name = kv.first.Scalar();
      set(name, number(kv.second.Scalar(), where + ": " + name), in_file, where);
    }
  }
  std::set<std::string> on_command_line;
  for (const auto& p : o.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--param '" + p + "': expected name=value");
    set(p.substr(0, eq), number(p.substr(eq + 1), "--param " + p.substr(0, eq)), on_command_line, "--param");
  }
  Request q = trajopt::make_request(o.kind, params);
  if (!o.record.empty()) {
    std::ifstream in(o.record);
    if (!in) throw UsageError(o.record + ": cannot read");
    int line_no = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_no;
      if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-' || line[0] == '.'))
        continue;  // a header
      std::stringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');)
        q.data().push_back(number(f, o.record + ":" + std::to_string(line_no)));
    }
  }
  return q;
}

void print_reply(const Reply& r, std::ostream& out) {
  char buf[256];
  out << "request " << r.request_id() << " (" << r.kind() << "): " << r.status()
      << (r.message().size() == 0 ? "" : ": " + r.message().to_string()) << "\n";
  if (r.status() != "ok") return;
  if (!r.program().empty()) {
    out << "program (" << r.program().size() << " segments):\n  #  sign  bank_deg  duration_s  duration_tau\n";
    for (std::size_t i = 0; i < r.program().size(); ++i) {
      const auto& s = r.program()[i];
      std::snprintf(buf, sizeof buf, "  %zu  %+d  %8.3f  %10.4f  %.17g\n", i + 1, static_cast<int>(s.bank_sign()),
                    s.bank() * 180.0 / 3.141592653589793, s.duration(), s.duration_tau());
      out << buf;
    }
  }
  if (r.kind() == "desired_trajectory") {  // the capture path: x, y and the slope in controls (docs/trajopt.md)
    if (!r.x().empty())
      out << "capture path: " << r.x().size() << " samples, Xg " << r.x().front() << " .. " << r.x().back()
          << " m, height " << r.y().front() << " .. " << r.y().back() << " m\n";
  } else if (!r.controls().empty()) {
    const bool capture = r.kind() == "glideslope_capture";
    out << (capture ? "controls (node: dT, dB rad, dH rad, dA rad):\n" : "k1..k7, nu1..nu5:\n");
    const std::size_t per = capture ? 4 : r.controls().size();
    for (std::size_t i = 0; i < r.controls().size(); i += per) {
      out << "  " << (capture ? std::to_string(i / per) + ":" : "");
      for (std::size_t j = i; j < i + per && j < r.controls().size(); ++j) {
        std::snprintf(buf, sizeof buf, " %.6g", r.controls()[j]);
        out << buf;
      }
      out << "\n";
    }
  }
  std::snprintf(buf, sizeof buf, "cost %.9g  iterations %d  |Psi| %.3g  compute %.3f ms\n", r.cost(),
                static_cast<int>(r.iterations()), r.psi_norm(), r.compute_seconds() * 1e3);
  out << buf;
  for (std::size_t i = 0; i < r.result_names().size(); ++i) {
    std::snprintf(buf, sizeof buf, "  %s = %.10g\n", r.result_names()[i].c_str(), r.result_values()[i]);
    out << buf;
  }
  if (!r.t().empty())
    out << "trajectory: " << r.t().size() << " samples, t " << r.t().front() << " .. " << r.t().back() << " s\n";
}

void write_trajectory(const Reply& r, const std::string& file) {
  std::ofstream csv(file);
  if (!csv) throw std::runtime_error(file + ": cannot write");
  csv.precision(17);
  if (r.kind() == "desired_trajectory") {
    csv << "x,height,slope\n";
    for (std::size_t i = 0; i < r.x().size(); ++i) csv << r.x()[i] << "," << r.y()[i] << "," << r.controls()[i] << "\n";
    return;
  }
  csv << "t,x,y,z,heading\n";
  for (std::size_t i = 0; i < r.t().size(); ++i)
    csv << r.t()[i] << "," << r.x()[i] << "," << r.y()[i] << "," << r.z()[i] << "," << r.heading()[i] << "\n";
}

std::chrono::milliseconds ms(double seconds) { return std::chrono::milliseconds(static_cast<long long>(seconds * 1e3)); }

}  // namespace

int optimize(const OptimizeOptions& o) {
  if (o.attach && o.domain < 0) {
    std::cerr << "landsim optimize: --attach needs --domain\n";
    return 2;
  }
  if (o.attach && !o.scenario.empty()) {
    std::cerr << "landsim optimize: --scenario is for a trajopt started here; with --attach the running one's counts\n";
    return 2;
  }
  Request q;
  try {
    q = build_request(o);
  } catch (const std::exception& e) {  // UsageError, YAML::Exception
    std::cerr << "landsim optimize: " << e.what() << "\n";
    return 2;
  }
  const int domain = o.domain >= 0 ? o.domain : landsim::dds::reserve_domain();
  landsim::dds::install_signal_handlers();
  trajopt::OptimizationClient client(domain, "optimize-" + std::to_string(getpid()));
  Processes own;  // a trajopt started here, stopped when the command ends
  if (!client.connect(ms(o.domain >= 0 ? o.connect_timeout : 0.001))) {
    if (o.attach) {
      std::cerr << "landsim optimize: no trajopt answers on domain " << domain << " within " << o.connect_timeout
                << " s\n";
      return 4;
    }
    const std::string log =
        (std::filesystem::temp_directory_path() / ("landsim-trajopt-" + std::to_string(getpid()) + ".log")).string();
    std::vector<std::string> args{"--domain", std::to_string(domain)};
    if (!o.scenario.empty()) args.insert(args.end(), {"--scenario", o.scenario});
    own.spawn("trajopt", service_path("trajopt"), args, log);
    if (!o.quiet) std::cerr << "landsim optimize: started landsim-trajopt on domain " << domain << " (log " << log << ")\n";
    if (!client.connect(std::chrono::seconds(30))) {
      const auto dead = own.reap();
      std::cerr << "landsim optimize: the trajopt started on domain " << domain << " does not answer"
                << (dead ? " (" + Processes::describe(*dead) + ")" : "") << "; see " << log << "\n";
      return 4;
    }
  } else if (!o.scenario.empty() && !o.quiet) {
    std::cerr << "landsim optimize: --scenario not used: a trajopt answers on domain " << domain << " already\n";
  }
  Reply r;
  try {
    r = client.call(q, ms(o.timeout), [&](const Reply& p) {
      if (o.quiet) return;
      if (p.message() == "accepted") std::cerr << "  accepted\n";
      else std::fprintf(stderr, "  iteration %d  J %.9g  |Psi| %.3g\n", static_cast<int>(p.iterations()), p.cost(), p.psi_norm());
    });
  } catch (const std::exception& e) {
    std::cerr << "landsim optimize: " << e.what() << "\n";
    return 4;
  }
  print_reply(r, std::cout);
  if (r.status() != "ok") {
    std::cerr << "landsim optimize: " << r.kind() << " request refused: " << r.message() << "\n";
    return 3;
  }
  if (!o.trajectory_csv.empty()) write_trajectory(r, o.trajectory_csv);
  return 0;
}

}  // namespace landsim::orchestrator
