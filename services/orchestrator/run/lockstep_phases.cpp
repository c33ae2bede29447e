// The lockstep master's phases (lockstep_master.hpp, docs/architecture.md "Time: lockstep"): the services started,
// every one ready, the steps granted, the recorder's last frame awaited, the run folder's summary written.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "landsim/dds/service.hpp"
#include "lockstep_master.hpp"
#include "run_folder.hpp"
#include "summary_message.hpp"

namespace landsim::orchestrator {

using landsim::dds::Role;

int LockstepMaster::run() {
  if (auto code = start_services()) return *code;
  if (auto code = await_ready()) return *code;
  send_run_config();
  if (auto code = grant_until_end()) return *code;
  if (auto code = await_recorder()) return *code;
  return finish();
}

std::optional<int> LockstepMaster::start_services() {
  std::cerr << "landsim: run " << s_.file << " on DDS domain " << plan_.domain << ": starting "
            << names(plan_.services, false) << std::endl;
  // With a --domain of one's own choosing, another run may hold it: a moment for discovery before anything starts.
  if (o_.domain >= 0) {
    p_.wait_until([&] { return p_.roster().i_am_duplicate(); }, std::chrono::milliseconds(300));
    std::lock_guard<std::mutex> lock(p_.mutex());
    watch();
  }
  if (!gone_.empty()) {
    std::cerr << "landsim: " << gone_ << "\n";
    return 4;
  }
  for (const Launch& l : plan_.services)
    if (l.elsewhere)
      std::cerr << "landsim: waiting " << o_.connect_timeout << " s for the '" << l.name() << "' (" << plan_.option
                << "); start one with:\n  " << l.command_line() << std::endl;
    else
      children_.spawn(l.name(), l.program, l.args, o_.out + "/" + l.name() + ".log");
  start_ = Clock::now();
  return std::nullopt;
}

// 1. Every service ready (its endpoints matched to the topology's peers), and our own endpoints matched. Those started
// elsewhere have --connect-timeout to appear; then every service has 60 s (240 s with trajopt's solves).
std::optional<int> LockstepMaster::await_ready() {
  const auto connect_deadline =
      start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.connect_timeout));
  // The autopilot is ready once trajopt has solved a runway vehicle's desired trajectory (≈ 5 s of CPU a vehicle,
  // one after another): more time then, beyond the autopilot's own 180 s for an answer.
  const std::chrono::seconds ready_limit(solving_ ? 240 : 60);
  auto ready_deadline = start_ + ready_limit;
  bool appeared = plan_.elsewhere.empty();
  while (!p_.wait_until([&] { take(); return all_ready(); }, std::chrono::milliseconds(100))) {
    if (dead()) return fail(failure_);
    if (landsim::dds::stop_requested()) return fail("interrupted");
    const std::vector<Role> absent = not_ready(plan_.elsewhere);
    if (!appeared && absent.empty()) {
      appeared = true;
      ready_deadline = std::max(ready_deadline, Clock::now() + ready_limit);
    }
    if (!absent.empty() && Clock::now() > connect_deadline) {
      std::vector<std::string> hints;
      for (const Launch& l : plan_.services)
        if (std::find(absent.begin(), absent.end(), l.role) != absent.end())
          hints.push_back("start the '" + l.name() + "' with: " + l.command_line());
      std::ostringstream why;
      why << "no " << quoted_names(absent) << " appeared on domain " << plan_.domain << " within " << o_.connect_timeout
          << " s (" << plan_.option << ")";
      return fail(why.str(), hints);
    }
    if (Clock::now() > ready_deadline) {
      std::string missing;
      {
        std::lock_guard<std::mutex> lock(p_.mutex());
        for (Role r : not_ready(plan_.topology.services())) missing += " " + std::string(landsim::dds::role_name(r));
        if (!own_->matched()) missing += " (the orchestrator: " + own_->waiting_for() + ")";
      }
      return fail("services not ready within " + std::to_string(ready_limit.count()) + " s:" + missing);
    }
  }
  return std::nullopt;
}

void LockstepMaster::send_run_config() {
  landsim::msg::RunConfig rc;
  rc.run_id(plan_.run_id);
  rc.scenario(plan_.scenario.substr(0, 512));
  rc.vehicles(static_cast<uint32_t>(s_.vehicles.size()));
  rc.frame(s_.frame);
  rc.end_time(s_.end_time);
  rc.window(o_.window);
  config_.write(rc);
}

long LockstepMaster::slowest_running() const {
  long slowest = std::lround(s_.end_time / s_.frame) + 1;
  for (const auto& [id, pr] : progress_)
    if (!pr.ended) slowest = std::min(slowest, pr.step);
  return slowest;
}

// The window ahead of the slowest running vehicle, paced by the wall clock in real-time mode. A grant wakes every
// service of the run (issue 14: one a frame was a third of the run's deliveries): the next is written once it moves
// the limit by half a window, or once the vehicles are within half a window of the limit (a checkpoint's boundary
// holds the limit back); paced in real time, at every frame.
bool LockstepMaster::grant(long slowest, bool checkpoint_moved) {
  long grant = slowest + o_.window;
  if (o_.realtime > 0) {
    const double wall = std::chrono::duration<double>(Clock::now() - run_start_).count();
    grant = std::min(grant, o_.resume_from + static_cast<long>(std::floor(o_.realtime * wall / s_.frame)));
  }
  grant = checkpoints_.limit(grant);
  const long batch = o_.realtime > 0 ? 1 : std::max(1L, static_cast<long>(o_.window) / 2);
  if (!((grant > granted_ && (grant >= granted_ + batch || slowest + batch > granted_)) || checkpoint_moved)) return false;
  granted_ = std::max(granted_, grant);
  landsim::msg::StepGrant g;
  g.step_max(granted_);
  g.stop(false);
  checkpoints_.fill(g);
  grants_.write(g);
  return true;
}

// 2. Grant steps until every vehicle has ended.
std::optional<int> LockstepMaster::grant_until_end() {
  registry_.emplace(RunEntry{0, plan_.domain, plan_.run_id, plan_.scenario, std::filesystem::absolute(o_.out).string(), "", 0,
                             s_.end_time});
  run_start_ = Clock::now();
  auto next_report = run_start_;
  // A run that is alive but does not move (a service hung in its own loop, a lost sample) stops, naming where.
  const std::chrono::seconds stall_limit(solving_ ? 240 : 30);
  auto last_move = run_start_;
  long last_slowest = -2;
  while (true) {
    long slowest = 0;
    {
      std::lock_guard<std::mutex> lock(p_.mutex());
      take();
      if (std::all_of(progress_.begin(), progress_.end(), [](const auto& v) { return v.second.ended; })) break;
      slowest = slowest_running();
    }
    if (slowest != last_slowest) last_slowest = slowest, last_move = Clock::now();
    if (Clock::now() - last_move > stall_limit) {
      std::ostringstream why;
      why << "the run has not moved for " << stall_limit.count() << " s: ";
      for (const auto& [id, pr] : progress_)
        if (!pr.ended && pr.step == slowest) why << "vehicle " << id << " is at step " << slowest << " ";
      why << "(granted up to " << granted_ << "; every service is alive: one of them waits for a sample that never "
          << "came, see the services' logs in " << o_.out << ")";
      return fail(why.str());
    }
    grant(slowest, checkpoints_.advance(slowest));
    registry_->reached(static_cast<double>(std::max<long>(slowest, 0)) * s_.frame);
    if (!o_.quiet && Clock::now() >= next_report) {
      const double wall = std::chrono::duration<double>(Clock::now() - run_start_).count();
      const double t = static_cast<double>(std::max<long>(slowest, 0)) * s_.frame;
      spdlog::info("t = {:7.2f} s of {:.0f} s  real-time factor {:.0f}x  (domain {})", t, s_.end_time,
                   wall > 0 ? t / wall : 0.0, plan_.domain);
      next_report += std::chrono::seconds(1);
    }
    // Wake when the slowest running vehicle has moved (a new grant is due) or every vehicle has ended.
    p_.wait_until([&] { take(); return slowest_running() > slowest || checkpoints_.due(); },
                  std::chrono::milliseconds(o_.realtime > 0 ? 5 : 100));
    if (dead()) return fail(failure_);
    if (landsim::dds::stop_requested()) return fail("interrupted");
    if (const auto why = checkpoints_.stalled()) return fail(*why);
  }
  return std::nullopt;
}

// 3. The recorder has every frame and every summary is in. The recorder is outside the lockstep and may lag; it has
// as long as the run took, and at least 20 s.
std::optional<int> LockstepMaster::await_recorder() {
  const auto end_deadline = Clock::now() + std::max<Clock::duration>(Clock::now() - run_start_, std::chrono::seconds(20));
  const auto finished = [&] { return recorded_ && summary_.size() == s_.vehicles.size(); };
  while (!finished()) {
    p_.wait_until([&] { take(); return finished(); }, std::chrono::milliseconds(100));
    if (dead()) return fail(failure_);
    if (Clock::now() > end_deadline)
      return fail(std::string("the recorder did not finish in time after the last vehicle ended (") +
                  (recorded_ ? "frames recorded" : "frames not recorded") + ", " + std::to_string(summary_.size()) +
                  " of " + std::to_string(s_.vehicles.size()) + " summaries)");
  }
  return std::nullopt;
}

// The services stopped, the run folder's summary written.
int LockstepMaster::finish() {
  const double wall = std::chrono::duration<double>(Clock::now() - run_start_).count();
  stop("end of run");
  children_.stop_all(5.0);
  collect_logs(std::chrono::seconds(15));

  sim::RunResult r;
  for (const auto& v : s_.vehicles) r.vehicles.push_back(services::result_of(summary_.at(static_cast<unsigned>(v.id))));
  std::vector<ProcessUsage> usage;
  struct rusage self {};
  getrusage(RUSAGE_SELF, &self);
  usage.push_back(process_usage("orchestrator", self));
  for (const Child& c : children_.children()) usage.push_back(process_usage(c.name, c.usage));
  write_summary(o_.out, s_, r, wall, usage);
  if (o_.result) *o_.result = r;
  std::cout << "run " << s_.file << " -> " << o_.out << " (distributed, " << plan_.services.size()
            << " services, domain " << plan_.domain << ", " << wall << " s wall, real-time factor "
            << (wall > 0 ? r.flown() / wall : 0) << "x)\n"
            << summary_table(s_, r);
  return r.diverged() ? 3 : 0;
}

}  // namespace landsim::orchestrator
