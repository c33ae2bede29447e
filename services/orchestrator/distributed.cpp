#include "distributed.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "landsim/dds/readiness.hpp"
#include "landsim/dds/service.hpp"
#include "launch.hpp"
#include "processes.hpp"
#include "run_folder.hpp"
#include "run_topology.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Progress {
  long step = -1;   // the latest state seen
  bool ended = false;
};

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

}  // namespace

int run_distributed(const sim::Scenario& s, const DistributedOptions& o) {
  using landsim::dds::Role;
  const landsim::dds::Topology topology = services::run_topology(s);
  const std::vector<Role> elsewhere = started_elsewhere(topology, o.without, o.attach);  // before anything starts
  const std::string option = o.attach ? "--attach" : "--without " + join(o.without, ",");
  const int domain = o.domain >= 0 ? o.domain : landsim::dds::reserve_domain();
  const std::string scenario = fs::absolute(s.file).string();
  const std::string secure = o.secure.empty() ? "" : fs::absolute(o.secure).lexically_normal().string();
  if (!secure.empty()) check_secure_folder(topology, secure);
  const std::vector<Launch> services =
      launches(topology, elsewhere, domain, scenario, fs::absolute(o.out).string(), secure);
  fs::create_directories(o.out);
  const std::string elsewhere_line = elsewhere.empty() ? "none" : names(services, true, " ") + " (" + option + ")";
  write_manifest(o.out, s, "distributed",
                 {"domain " + std::to_string(domain), "services " + names(services, false, " "),
                  "started elsewhere " + elsewhere_line});

  landsim::dds::install_signal_handlers();
  landsim::dds::Participant p(domain, "orchestrator", {secure, "orchestrator"});
  landsim::dds::Writer<landsim::msg::StepGrant> grants(p);
  landsim::dds::Writer<landsim::msg::RunConfig> config(p);
  landsim::dds::Reader<landsim::msg::VehicleState> states(p);
  landsim::dds::Reader<landsim::msg::VehicleEnd> ends(p);
  landsim::dds::Reader<landsim::msg::Event> events(p);
  landsim::dds::Reader<landsim::msg::Summary> summaries(p);
  const landsim::dds::Readiness own(p.endpoints(), Role::orchestrator, topology);

  std::cout << "landsim: run " << s.file << " on DDS domain " << domain << ": starting " << names(services, false)
            << std::endl;
  Processes children;
  for (const Launch& l : services)
    if (l.elsewhere)
      std::cout << "landsim: waiting " << o.connect_timeout << " s for the '" << l.name() << "' (" << option
                << "); start one with:\n  " << l.command_line() << std::endl;
    else
      children.spawn(l.name(), l.program, l.args, o.out + "/" + l.name() + ".log");

  const auto start = Clock::now();
  std::set<std::string> ready;  // the roles (and names) that announced ready
  std::map<unsigned, Progress> progress;
  for (const auto& v : s.vehicles) progress[static_cast<unsigned>(v.id)] = {};
  std::map<unsigned, landsim::msg::Summary> summary;
  bool recorded = false;
  std::string failure;

  // Everything that arrived, under the lock.
  const auto take = [&] {
    for (auto& e : events.pending()) {
      if (e.kind() == "ready") ready.insert({e.text().to_string(), e.source().to_string()});
      if (e.kind() == "recorded") recorded = true;
      if (e.kind() == "diverged" && !o.quiet) spdlog::warn("{}", e.text());
    }
    for (auto& m : states.pending())
      if (auto it = progress.find(m.vehicle()); it != progress.end()) it->second.step = std::max<long>(it->second.step, m.step());
    for (auto& m : ends.pending())
      if (auto it = progress.find(m.vehicle()); it != progress.end()) it->second.ended = true;
    for (auto& m : summaries.pending()) summary[m.vehicle()] = m;
    events.pending().clear();
    states.pending().clear();
    ends.pending().clear();
    summaries.pending().clear();
  };
  // A dead child stops the run (checked whenever the wait wakes, at least every 100 ms).
  const auto dead = [&] {
    if (auto c = children.reap()) {
      failure = "service '" + c->name + "' (pid " + std::to_string(c->pid) + ") " + Processes::describe(*c) +
                "; see " + o.out + "/" + c->name + ".log";
      return true;
    }
    return false;
  };
  const auto stop = [&](const std::string& reason) {
    landsim::msg::StepGrant g;
    g.step_max(-1);
    g.stop(true);
    g.reason(reason.substr(0, 128));
    grants.write(g);
    // The services started elsewhere learn of the stop only from the grant: it reaches them before we leave.
    if (!elsewhere.empty()) grants.acknowledged(std::chrono::seconds(1));
  };
  const auto fail = [&](const std::string& why, const std::vector<std::string>& hints = {}) {
    std::cerr << "landsim: " << why << "; stopping the run\n";
    for (const auto& h : hints) std::cerr << "landsim: " << h << "\n";
    stop(why);
    children.stop_all(1.5);
    return 4;
  };
  const auto not_ready = [&](const std::vector<Role>& roles) {
    std::vector<Role> out;
    for (Role r : roles)
      if (!ready.count(landsim::dds::role_name(r))) out.push_back(r);
    return out;
  };
  const auto all_ready = [&] { return not_ready(topology.services()).empty() && own.matched(); };

  // 1. Every service ready (its endpoints matched to the topology's peers), and our own endpoints matched. Those
  // started elsewhere have --connect-timeout to appear; then every service has 60 s (240 s with trajopt's solves).
  const auto connect_deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.connect_timeout));
  // The autopilot is ready once trajopt has solved a runway vehicle's desired trajectory (≈ 5 s of CPU a vehicle,
  // one after another): more time then, beyond the autopilot's own 180 s for an answer.
  const bool solving = std::any_of(s.vehicles.begin(), s.vehicles.end(), [](const auto& v) { return v.anthropocentric; });
  const std::chrono::seconds ready_limit(solving ? 240 : 60);
  auto ready_deadline = start + ready_limit;
  bool appeared = elsewhere.empty();
  while (!all_ready()) {
    p.wait_until([&] { take(); return all_ready(); }, std::chrono::milliseconds(100));
    if (dead()) return fail(failure);
    if (landsim::dds::stop_requested()) return fail("interrupted");
    const std::vector<Role> absent = not_ready(elsewhere);
    if (!appeared && absent.empty()) {
      appeared = true;
      ready_deadline = std::max(ready_deadline, Clock::now() + ready_limit);
    }
    if (!absent.empty() && Clock::now() > connect_deadline) {
      std::vector<std::string> hints;
      for (const Launch& l : services)
        if (std::find(absent.begin(), absent.end(), l.role) != absent.end())
          hints.push_back("start the '" + l.name() + "' with: " + l.command_line());
      std::ostringstream why;
      why << "no " << quoted_names(absent) << " appeared on domain " << domain << " within " << o.connect_timeout
          << " s (" << option << ")";
      return fail(why.str(), hints);
    }
    if (Clock::now() > ready_deadline) {
      std::string missing;
      for (Role r : not_ready(topology.services())) missing += " " + std::string(landsim::dds::role_name(r));
      if (!own.matched()) missing += " (the orchestrator: " + own.waiting_for() + ")";
      return fail("services not ready within " + std::to_string(ready_limit.count()) + " s:" + missing);
    }
  }
  landsim::msg::RunConfig rc;
  rc.run_id(fs::path(o.out).filename().string().substr(0, 64));
  rc.scenario(scenario.substr(0, 512));
  rc.vehicles(static_cast<uint32_t>(s.vehicles.size()));
  rc.frame(s.frame);
  rc.end_time(s.end_time);
  rc.window(o.window);
  config.write(rc);

  // 2. Grant steps: the window ahead of the slowest running vehicle, paced by the wall clock in real-time mode.
  const auto run_start = Clock::now();
  long granted = -1;
  auto next_report = run_start;
  const long last_step = std::lround(s.end_time / s.frame);
  while (true) {
    long slowest = last_step + 1;
    bool all_ended = true;
    {
      std::lock_guard<std::mutex> lock(p.mutex());
      take();
      for (const auto& [id, pr] : progress)
        if (!pr.ended) {
          all_ended = false;
          slowest = std::min(slowest, pr.step);
        }
    }
    if (all_ended) break;
    long grant = slowest + o.window;
    if (o.realtime > 0) {
      const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
      grant = std::min(grant, static_cast<long>(std::floor(o.realtime * wall / s.frame)));
    }
    if (grant > granted) {
      granted = grant;
      landsim::msg::StepGrant g;
      g.step_max(granted);
      g.stop(false);
      grants.write(g);
    }
    if (!o.quiet && Clock::now() >= next_report) {
      const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
      const double t = static_cast<double>(std::max<long>(slowest, 0)) * s.frame;
      spdlog::info("t = {:7.2f} s of {:.0f} s  real-time factor {:.0f}x  (domain {})", t, s.end_time,
                   wall > 0 ? t / wall : 0.0, domain);
      next_report += std::chrono::seconds(1);
    }
    // Wake when the slowest running vehicle has moved (a new grant is due) or every vehicle has ended.
    p.wait_until(
        [&] {
          take();
          long now_slowest = last_step + 1;
          for (const auto& [id, pr] : progress)
            if (!pr.ended) now_slowest = std::min(now_slowest, pr.step);
          return now_slowest > slowest;
        },
        std::chrono::milliseconds(o.realtime > 0 ? 5 : 100));
    if (dead()) return fail(failure);
    if (landsim::dds::stop_requested()) return fail("interrupted");
  }

  // 3. The recorder has every frame and every summary is in: stop the services and write the run folder.
  // The recorder is outside the lockstep and may lag; it has as long as the run took, and at least 20 s.
  const auto end_deadline = Clock::now() + std::max<Clock::duration>(Clock::now() - run_start, std::chrono::seconds(20));
  while (!(recorded && summary.size() == s.vehicles.size())) {
    p.wait_until([&] { take(); return recorded && summary.size() == s.vehicles.size(); }, std::chrono::milliseconds(100));
    if (dead()) return fail(failure);
    if (Clock::now() > end_deadline)
      return fail(std::string("the recorder did not finish in time after the last vehicle ended (") +
                  (recorded ? "frames recorded" : "frames not recorded") + ", " + std::to_string(summary.size()) +
                  " of " + std::to_string(s.vehicles.size()) + " summaries)");
  }
  const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
  stop("end of run");
  children.stop_all(5.0);

  sim::RunResult r;
  for (const auto& v : s.vehicles) {
    const auto& m = summary.at(static_cast<unsigned>(v.id));
    sim::VehicleResult vr;
    vr.vehicle = v.id;
    vr.reason = sim::end_reason(m.end().to_string());
    vr.message = m.message();
    vr.last.t = m.t();
    vr.last.x = State::Zero();
    vr.last.x[kXg] = m.x();
    vr.last.x[kYg] = m.height();
    vr.last.x[kZg] = m.z();
    vr.last.x[kTheta] = m.pitch();
    vr.last.x[kGamma] = m.bank();
    vr.last.x[kPsi] = m.heading();
    vr.last.climb_rate = -m.sink_rate();
    vr.last.airspeed = m.airspeed();
    vr.landing = vr.last;
    vr.landing.x[kXg] = m.landing_x();
    vr.landing.x[kYg] = m.landing_height();
    vr.landing.x[kZg] = m.landing_z();
    vr.landing.x[kPsi] = m.landing_heading();
    vr.approach = {m.peak_load_factor(), m.max_glideslope_deviation(), m.max_lateral_deviation(),
                   static_cast<long>(m.bank_limit_exceedances())};
    r.vehicles.push_back(vr);
  }
  write_summary(o.out, s, r, wall);
  std::cout << "run " << s.file << " -> " << o.out << " (distributed, " << services.size() << " services, domain "
            << domain << ", " << wall << " s wall, real-time factor " << (wall > 0 ? s.end_time / wall : 0) << "x)\n"
            << summary_table(s, r);
  return r.diverged() ? 3 : 0;
}

}  // namespace landsim::orchestrator
