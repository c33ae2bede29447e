#include "client.hpp"

#include <stdexcept>

namespace landsim::trajopt {

Request make_request(const std::string& kind, const std::vector<std::pair<std::string, double>>& parameters) {
  Request q;
  q.kind(kind);
  for (const auto& [name, value] : parameters) {
    q.names().push_back(name);
    q.values().push_back(value);
  }
  return q;
}

OptimizationClient::OptimizationClient(int domain, const std::string& requester)
    : requester_(requester.substr(0, 48)),
      own_(std::make_unique<landsim::dds::Participant>(domain, requester)),
      participant_(*own_),
      requests_(participant_),
      replies_(participant_) {}

OptimizationClient::OptimizationClient(landsim::dds::Participant& participant, const std::string& requester)
    : requester_(requester.substr(0, 48)), participant_(participant), requests_(participant_), replies_(participant_) {}

void OptimizationClient::sort_replies() {
  for (auto& r : replies_.pending())
    if (sent_.count(r.request_id().to_string())) inbox_[r.request_id().to_string()].push_back(std::move(r));
  replies_.pending().clear();
}

bool OptimizationClient::connect(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::set<std::string> pings;
  while (std::chrono::steady_clock::now() < deadline && !landsim::dds::stop_requested()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (!participant_.wait_until([&] { return requests_.matched() >= 1 && replies_.matched() >= 1; }, left)) break;
    pings.insert(send(make_request("ping", {})));
    const bool answered = participant_.wait_until(
        [&] {
          sort_replies();
          for (const auto& id : pings)
            if (inbox_.count(id)) return true;
          return false;
        },
        std::min(std::chrono::milliseconds(200), left));
    if (answered) {
      std::lock_guard<std::mutex> lock(participant_.mutex());
      for (const auto& id : pings) inbox_.erase(id), sent_.erase(id);
      return true;
    }
  }
  return false;
}

std::string OptimizationClient::send(Request q) {
  if (q.request_id().size() == 0) q.request_id(requester_ + "-" + std::to_string(next_++));
  if (q.requester().size() == 0) q.requester(requester_);
  {
    std::lock_guard<std::mutex> lock(participant_.mutex());
    sent_.insert(q.request_id().to_string());
  }
  requests_.write(q);
  return q.request_id().to_string();
}

Reply OptimizationClient::await(const std::string& id, std::chrono::milliseconds timeout,
                                const std::function<void(const Reply&)>& on_progress) {
  Reply final_reply;
  bool done = false;
  participant_.wait_until(
      [&] {
        sort_replies();
        auto it = inbox_.find(id);
        if (it == inbox_.end()) return false;
        for (auto& r : it->second) {
          if (r.status() == "progress") {
            if (on_progress) on_progress(r);
          } else if (!done) {
            final_reply = std::move(r);
            done = true;
          }
        }
        it->second.clear();
        if (done) inbox_.erase(it), sent_.erase(id);
        return done;
      },
      timeout);
  if (!done)
    throw std::runtime_error(landsim::dds::stop_requested()
                                 ? "interrupted while waiting for the reply to '" + id + "'"
                                 : "no reply to '" + id + "' within " + std::to_string(timeout.count()) + " ms");
  return final_reply;
}

}  // namespace landsim::trajopt
