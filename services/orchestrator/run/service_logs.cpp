#include "service_logs.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace landsim::orchestrator {

namespace {

constexpr std::size_t kChunk = 4000;  // bytes a sample (ServiceLog.text holds 4096)

}  // namespace

void LogForwarder::send(const std::string& service, Log& log) {
  std::ifstream in(log.file, std::ios::binary);
  if (!in) return;  // not written yet
  in.seekg(static_cast<std::streamoff>(log.offset));
  std::vector<char> bytes(kChunk);
  while (in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())) || in.gcount() > 0) {
    msg::ServiceLog m;
    m.host(host_);
    m.service(service);
    m.offset(log.offset);
    m.text(std::string(bytes.data(), static_cast<std::size_t>(in.gcount())));
    m.done(false);
    writer_.write(m);
    log.offset += static_cast<std::uint64_t>(in.gcount());
  }
}

void LogForwarder::forward() {
  for (auto& [service, log] : logs_)
    if (!log.done) send(service, log);
}

void LogForwarder::ended(const std::string& service) {
  const auto it = logs_.find(service);
  if (it == logs_.end() || it->second.done) return;
  send(service, it->second);
  msg::ServiceLog m;
  m.host(host_);
  m.service(service);
  m.offset(it->second.offset);
  m.done(true);
  writer_.write(m);
  it->second.done = true;
}

bool LogForwarder::finish(std::chrono::milliseconds timeout) {
  for (auto& [service, log] : logs_) ended(service);
  msg::ServiceLog m;
  m.host(host_);
  m.done(true);
  writer_.write(m);
  return writer_.acknowledged(timeout);
}

void LogCollector::take(std::deque<msg::ServiceLog>& samples) {
  for (const msg::ServiceLog& m : samples) {
    const std::string host = m.host().to_string(), service = m.service().to_string(), text = m.text().to_string();
    if (service.empty()) {
      if (m.done()) waiting_.erase(host);
      continue;
    }
    std::uint64_t& written = written_[{host, service}];
    const std::filesystem::path dir = std::filesystem::path(folder_) / "logs" / host;
    std::filesystem::create_directories(dir);
    std::ofstream out(dir / (service + ".log"), std::ios::binary | std::ios::app);
    if (m.offset() != written)  // a reliable writer's samples come whole and in order: this is a restarted host
      out << "\n[landsim: the log resumes at byte " << m.offset() << " after " << written << "]\n";
    out << text;
    written = m.offset() + text.size();
  }
  samples.clear();
}

std::string LogCollector::missing() const {
  std::string out;
  for (const auto& h : waiting_) out += (out.empty() ? "" : ", ") + h;
  return out;
}

}  // namespace landsim::orchestrator
