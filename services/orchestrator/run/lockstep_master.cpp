// The lockstep master's ears and its stop (lockstep_master.hpp): what it hears from the run, and how the run ends
// when a member of it is gone.
#include "lockstep_master.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include <spdlog/spdlog.h>

namespace landsim::orchestrator {

using landsim::dds::Role;

LockstepMaster::LockstepMaster(const sim::Scenario& s, const DistributedOptions& o, const RunPlan& plan,
                               RunCheckpoints& checkpoints, bool& service_died)
    : s_(s), o_(o), plan_(plan), checkpoints_(checkpoints), service_died_(service_died),
      p_(plan.domain, landsim::dds::Member::me(Role::orchestrator, "orchestrator", plan.run_id), {plan.secure, "orchestrator"}),
      grants_(p_), config_(p_), steps_(p_), ends_(p_), events_(p_), summaries_(p_) {
  // The plant's progress (services/plant/progress_report.hpp: every few steps, not every state) looked at every
  // millisecond: well inside the half window of slack a grant leaves.
  p_.poll_every(std::chrono::milliseconds(1));
  if (plan.topology.has(Role::host)) logs_.emplace(p_), host_logs_.emplace(o.out, plan.hosts);
  own_.emplace(p_.endpoints(), Role::orchestrator, plan.topology, p_.roster());
  for (const auto& v : s.vehicles) progress_[static_cast<unsigned>(v.id)] = {};
  checkpoints_.resume(progress_);
  solving_ = std::any_of(s.vehicles.begin(), s.vehicles.end(), [](const auto& v) { return v.anthropocentric; });
}

// Who came and who went (roster.hpp), under the lock: a member of the run that is gone stops it; a second claimant
// of a role is refused (its samples are dropped everywhere) and named; a second orchestrator is us when another run
// holds the domain.
void LockstepMaster::watch() {
  const auto& deployment = plan_.deployment;
  for (const landsim::dds::Notice& n : p_.roster().take_notices()) {
    if (n.kind == landsim::dds::Notice::Kind::duplicate && n.who.role == Role::orchestrator && p_.roster().i_am_duplicate()) {
      if (gone_.empty()) gone_ = "domain " + std::to_string(plan_.domain) + " has a run already (its orchestrator " +
                                 n.owner.describe() + ", run " + n.owner.run + "); choose another --domain";
    } else if (n.kind == landsim::dds::Notice::Kind::unreachable) {
      if (gone_.empty())
        gone_ = "the orchestrator's host" + (deployment ? " " + deployment->orchestrator : std::string()) + ": " + n.text();
    } else if (n.kind == landsim::dds::Notice::Kind::gone) {
      if (gone_.empty()) {
        const bool host = n.who.role == Role::host;  // a host's `landsim host`, its name the host's
        gone_ = (host ? "the supervisor of host " : "service ") + n.text(), service_died_ = !host;  // --restart-failed
        // Over hosts, the host too: a lease that ran out there is most often the host's link.
        const sim::DeploymentHost* h =
            !deployment || !n.who.role ? nullptr
            : host                     ? deployment->host(n.who.name)
                                       : deployment->host_of(landsim::dds::role_name(*n.who.role), n.who.vehicles);
        if (h && h->name != deployment->orchestrator) {
          std::ostringstream where;
          where << "; it runs on host " << h->name << " (" << h->address << ")";
          if (n.how == landsim::dds::Departure::lease_expired)
            where << ", unreachable for the deployment's lease of " << deployment->lease << " s";
          gone_ += where.str();
        }
      }
      if (n.how == landsim::dds::Departure::lease_expired && !culprit_) culprit_ = n.who.pid;
    } else {
      std::cerr << "landsim: " << n.text() << std::endl;
    }
  }
}

// Everything that arrived, under the lock.
void LockstepMaster::take() {
  watch();
  for (auto& e : events_.pending()) {
    if (e.kind() == "ready") {  // "plant", or "plant 1,2" from one that serves some vehicles
      const std::string text = e.text().to_string();
      const std::size_t space = text.find(' ');
      auto& served = ready_.try_emplace(text.substr(0, space), std::set<unsigned>{}).first->second;
      if (space == std::string::npos) served.reset();
      else if (served)
        for (unsigned v : landsim::dds::vehicle_list(text.substr(space + 1))) served->insert(v);
    }
    if (e.kind() == "recorded") recorded_ = true;
    if (e.kind() == "write_failed") write_failed_ = e.text().to_string(), failed_writer_ = e.source().to_string();
    checkpoints_.heard(e);
    if (e.kind() == "diverged" && !o_.quiet) spdlog::warn("{}", e.text());
  }
  for (auto& m : steps_.pending())
    if (auto it = progress_.find(m.vehicle()); it != progress_.end()) it->second.step = std::max<long>(it->second.step, m.step());
  for (auto& m : ends_.pending())
    if (auto it = progress_.find(m.vehicle()); it != progress_.end()) it->second.ended = true;
  for (auto& m : summaries_.pending()) summary_[m.vehicle()] = m;
  if (logs_) host_logs_->take(logs_->pending());
  events_.pending().clear();
  steps_.pending().clear();
  ends_.pending().clear();
  summaries_.pending().clear();
}

// A dead child, a member of the run that is gone (stopped, hung, unreachable: its DDS lease of 1.5 s ran out, also
// one started elsewhere) or a service that could not write a file stops the run (checked whenever the wait wakes, at
// least every 100 ms).
bool LockstepMaster::dead() {
  if (auto c = children_.reap()) {
    service_died_ = true;
    if (WIFEXITED(c->status))  // it left on an error of its own: its last event, if any, names it
      p_.wait_until([&] { take(); return !write_failed_.empty(); }, std::chrono::milliseconds(500));
    failure_ = "service '" + c->name + "' (pid " + std::to_string(c->pid) + ") " + Processes::describe(*c) +
               (write_failed_.empty() ? "" : ": " + write_failed_) + "; see " + o_.out + "/" + c->name + ".log";
    return true;
  }
  {
    std::lock_guard<std::mutex> lock(p_.mutex());
    watch();
    failure_ = !write_failed_.empty() ? "service '" + failed_writer_ + "': " + write_failed_ : gone_;
  }
  if (culprit_) children_.kill_now(static_cast<pid_t>(culprit_));  // one of ours, stopped or hung: no grace helps
  return !failure_.empty();
}

void LockstepMaster::stop(const std::string& reason) {
  landsim::msg::StepGrant g;
  g.step_max(-1);
  g.stop(true);
  g.reason(reason.substr(0, 128));
  grants_.write(g);
  // The services started elsewhere learn of the stop only from the grant: it reaches them before we leave.
  if (!plan_.elsewhere.empty()) grants_.acknowledged(std::chrono::seconds(1));
}

// Over hosts: the other hosts' logs, whole once their services have ended after the stop (a host cut off cannot send
// them: it keeps its own).
void LockstepMaster::collect_logs(std::chrono::seconds limit) {
  if (host_logs_ && !p_.wait_until([&] { take(); return host_logs_->complete(); }, limit))
    std::cerr << "landsim: the logs of " << host_logs_->missing() << " did not all arrive in " << limit.count()
              << " s (what did is in " << o_.out << "/logs; each host keeps its own)\n";
}

int LockstepMaster::fail(const std::string& why, const std::vector<std::string>& hints) {
  std::cerr << "landsim: " << why << "; stopping the run\n";
  for (const auto& h : hints) std::cerr << "landsim: " << h << "\n";
  stop(why);
  children_.stop_all(1.5);
  collect_logs(std::chrono::seconds(5));
  return 4;
}

std::vector<Role> LockstepMaster::not_ready(const std::vector<Role>& roles) const {
  std::vector<Role> out;
  for (Role r : roles) {
    const auto it = ready_.find(landsim::dds::role_name(r));
    const bool every = it != ready_.end() && (!it->second || std::all_of(progress_.begin(), progress_.end(), [&](const auto& v) {
                                               return it->second->count(v.first);
                                             }));
    if (!every) out.push_back(r);
  }
  return out;
}

bool LockstepMaster::all_ready() const { return not_ready(plan_.topology.services()).empty() && own_->matched(); }

}  // namespace landsim::orchestrator
