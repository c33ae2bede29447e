#pragma once
// The logs of a run spread over hosts (docs/deployment.md "Logs"), on landsim/service_log: each host's `landsim host`
// forwards what its services write to their log files (LogForwarder), and the orchestrator writes them into its run
// folder, `logs/<host>/<service>.log` (LogCollector), so that the run folder holds every host's logs also when the
// hosts share no file system.
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/participant.hpp"

namespace landsim::orchestrator {

class LogForwarder {
 public:
  LogForwarder(dds::Participant& p, std::string host) : writer_(p), host_(std::move(host)) {}
  void watch(const std::string& service, const std::string& file) { logs_[service].file = file; }
  // What every file has gained since the last call.
  void forward();
  // The service has ended: the rest of its log, and that it is whole.
  void ended(const std::string& service);
  // Every service has ended: the host's last sample, then a wait for the orchestrator to acknowledge them all.
  bool finish(std::chrono::milliseconds timeout);

 private:
  struct Log {
    std::string file;
    std::uint64_t offset = 0;
    bool done = false;
  };
  void send(const std::string& service, Log& log);
  dds::Writer<msg::ServiceLog> writer_;
  std::string host_;
  std::map<std::string, Log> logs_;
};

class LogCollector {
 public:
  // folder: the run folder; hosts: those whose `landsim host` is to send its services' logs.
  LogCollector(std::string folder, const std::vector<std::string>& hosts) : folder_(std::move(folder)), waiting_(hosts.begin(), hosts.end()) {}
  // Appends what arrived to the logs (under the participant's lock; clears the queue).
  void take(std::deque<msg::ServiceLog>& samples);
  bool complete() const { return waiting_.empty(); }
  // "plant_host, world_host": the hosts whose logs are not whole yet.
  std::string missing() const;

 private:
  std::string folder_;
  std::set<std::string> waiting_;
  std::map<std::pair<std::string, std::string>, std::uint64_t> written_;  // (host, service) → bytes
};

}  // namespace landsim::orchestrator
