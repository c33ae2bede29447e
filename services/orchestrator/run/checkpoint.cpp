#include "checkpoint.hpp"

#include <cmath>
#include <filesystem>

#include "landsim/sim/checkpoint_file.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::chrono::seconds kCheckpointLimit{60};

std::string complete_file(const std::string& out, long boundary) {
  return sim::checkpoint_folder(out, boundary) + "/complete";
}

}  // namespace

RunCheckpoints::RunCheckpoints(const sim::Scenario& s, const DistributedOptions& o, const landsim::dds::Topology& run)
    : out_(fs::absolute(o.out).string()),
      every_(o.checkpoint_every > 0 ? std::max(1L, std::lround(o.checkpoint_every / s.frame)) : 0),
      last_step_(std::lround(s.end_time / s.frame)),
      next_(o.resume_from + (every_ > 0 ? every_ : 0)) {
  for (auto role : run.services())
    if (role != landsim::dds::Role::trajopt) roles_.insert(landsim::dds::role_name(role));
  if (o.resume_from > 0) {
    resume_folder_ = sim::checkpoint_folder(out_, o.resume_from);
    resumed_ = sim::read_plant_checkpoint(sim::checkpoint_folder(out_, o.resume_from) + "/plant.state");
  }
}

void RunCheckpoints::add_arguments(std::vector<Launch>& services) const {
  for (Launch& l : services) {
    if (l.role == landsim::dds::Role::trajopt) continue;  // it keeps nothing from one request to the next
    if (every_ > 0 && l.role != landsim::dds::Role::recorder) l.args.insert(l.args.end(), {"--out", out_});
    if (!resume_folder_.empty()) l.args.insert(l.args.end(), {"--resume", resume_folder_});
  }
}

void RunCheckpoints::heard(const landsim::msg::Event& e) {
  if (e.kind() == "checkpointed") answered_[static_cast<long>(e.step())].insert(e.text().to_string());
}

long RunCheckpoints::limit(long grant) const { return enabled() ? std::min(grant, next_ - 1) : grant; }

bool RunCheckpoints::due() const {
  if (!enabled()) return false;
  const auto it = answered_.find(next_);
  if (it == answered_.end()) return false;
  return sealed_ ? it->second.size() >= roles_.size() && std::includes(it->second.begin(), it->second.end(), roles_.begin(), roles_.end())
                 : it->second.count("plant") > 0;
}

bool RunCheckpoints::advance(long slowest) {
  if (!enabled()) return false;
  if (!asked_ && slowest >= next_ - 1) asked_ = Clock::now();
  if (!due()) return false;
  if (!sealed_) {
    sealed_ = true;
    return true;
  }
  sim::CheckpointOut complete(complete_file(out_, next_));
  complete.integer("boundary", next_);
  complete.commit();
  answered_.erase(next_);
  next_ += every_;
  sealed_ = false;
  asked_.reset();
  return true;
}

void RunCheckpoints::fill(landsim::msg::StepGrant& g) const {
  g.checkpoint(enabled() ? next_ : 0);
  g.sealed(enabled() && sealed_);
}

std::optional<std::string> RunCheckpoints::stalled() const {
  if (!asked_ || Clock::now() - *asked_ < kCheckpointLimit) return std::nullopt;
  std::string missing;
  const auto it = answered_.find(next_);
  for (const auto& role : roles_)
    if (it == answered_.end() || !it->second.count(role)) missing += " " + role;
  return "checkpoint " + std::to_string(next_) + " not complete within " + std::to_string(kCheckpointLimit.count()) +
         " s; not answered by:" + missing;
}

namespace {

// The boundaries that have a folder in checkpoints/.
std::vector<std::pair<long, fs::path>> checkpoint_folders(const std::string& out) {
  std::vector<std::pair<long, fs::path>> found;
  const fs::path folder = fs::path(out) / "checkpoints";
  if (!fs::is_directory(folder)) return found;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename();
    if (entry.is_directory() && !name.empty() && name.find_first_not_of("0123456789") == std::string::npos)
      found.emplace_back(std::stol(name), entry.path());
  }
  return found;
}

}  // namespace

long last_complete_checkpoint(const std::string& out) {
  long last = 0;
  for (const auto& [boundary, folder] : checkpoint_folders(out))
    if (fs::exists(folder / "complete")) last = std::max(last, boundary);
  return last;
}

void prepare_resume(const std::string& out, long boundary) {
  for (const auto& [k, folder] : checkpoint_folders(out))
    if (k > boundary) fs::remove_all(folder);
}

}  // namespace landsim::orchestrator
