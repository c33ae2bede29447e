// docs/topic-contract.md "Ownership and liveness": the end of a process of this host from a pidfd (process_watch.hpp).
#include "landsim/dds/process_watch.hpp"

#include <poll.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace landsim::dds {

namespace {

std::string host_name() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return host;
}

// The boot time, s since the epoch (/proc/stat's btime).
long long boot_time() {
  std::ifstream in("/proc/stat");
  std::string key;
  long long value = 0;
  while (in >> key) {
    if (key == "btime" && in >> value) return value;
    in.ignore(1 << 20, '\n');
  }
  return 0;
}

}  // namespace

bool is_this_process(long pid, const char* exe, long long since) {
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  if (!std::getline(comm, name) || name != exe) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command may hold spaces; the fields after it do not
  if (close == std::string::npos) return false;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  for (int i = 3; i < 22 && fields >> field; ++i) {
  }
  unsigned long long start_ticks = 0;  // field 22: the start, in clock ticks after boot
  if (!(fields >> start_ticks)) return false;
  const double started = static_cast<double>(boot_time()) + static_cast<double>(start_ticks) / sysconf(_SC_CLK_TCK);
  return started <= static_cast<double>(since) * 1e-9 + 1.0;
}

bool ProcessWatch::watch(const Member& m, const char* exe, std::function<void()> ended) {
  if (thread_ || m.host != host_name() || m.pid <= 0 || !is_this_process(m.pid, exe, m.since)) return false;
  const int fd = static_cast<int>(syscall(SYS_pidfd_open, static_cast<pid_t>(m.pid), 0));
  if (fd < 0) return false;  // gone already (the lease will tell), or a kernel before 5.3
  if (!is_this_process(m.pid, exe, m.since)) {  // the pid taken by another between the check and the open
    close(fd);
    return false;
  }
  thread_.emplace([this, fd, ended = std::move(ended)] {
    pollfd p{fd, POLLIN, 0};
    while (!stop_.load()) {
      if (poll(&p, 1, 100) > 0) {  // readable: the process has ended
        ended();
        break;
      }
    }
    close(fd);
  });
  return true;
}

ProcessWatch::~ProcessWatch() {
  stop_.store(true);
  if (thread_) thread_->join();
}

}  // namespace landsim::dds
