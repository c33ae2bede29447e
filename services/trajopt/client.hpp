#pragma once
// A requester of landsim-trajopt (docs/trajopt.md), for `landsim optimize`, the tests, the benchmark and a run's
// services (desired_trajectory_client.hpp): its own participant from the project's profile (or a service's), the
// request writer and the reply reader. connect() pings until a
// trajopt answers — only a reply proves the service's reply writer has matched our reader (discovery is
// asymmetric; a volatile reply written before that match would be lost).
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "landsim/dds/endpoints.hpp"
#include "reply.hpp"

namespace landsim::trajopt {

// A request of `kind` with named parameters (SI units).
Request make_request(const std::string& kind, const std::vector<std::pair<std::string, double>>& parameters);

class OptimizationClient {
 public:
  // On a participant of its own on `domain` …
  OptimizationClient(int domain, const std::string& requester);
  // … or on a service's (which must outlive the client).
  OptimizationClient(landsim::dds::Participant& participant, const std::string& requester);

  // Pings (a new request every 200 ms) until a trajopt answers or `timeout` passes; true when one answered.
  bool connect(std::chrono::milliseconds timeout);
  // Sends q under a fresh id "<requester>-<n>" (unless q has one); returns the id.
  std::string send(Request q);
  // The final ("ok" or "error") reply of `id`; every progress reply before it goes to on_progress. Throws
  // std::runtime_error after `timeout` or on a signal.
  Reply await(const std::string& id, std::chrono::milliseconds timeout,
              const std::function<void(const Reply&)>& on_progress = {});
  Reply call(const Request& q, std::chrono::milliseconds timeout,
             const std::function<void(const Reply&)>& on_progress = {}) {
    return await(send(q), timeout, on_progress);
  }
  const std::string& requester() const { return requester_; }
  int domain() const { return participant_.domain(); }

 private:
  void sort_replies();  // with the participant's lock held
  std::string requester_;
  std::unique_ptr<landsim::dds::Participant> own_;
  landsim::dds::Participant& participant_;
  landsim::dds::Writer<Request> requests_;
  landsim::dds::Reader<Reply> replies_;
  long long next_ = 0;
  std::set<std::string> sent_;
  std::map<std::string, std::vector<Reply>> inbox_;
};

}  // namespace landsim::trajopt
