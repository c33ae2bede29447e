// landsim-link-delay: the delay between test hosts (issue 15, docs/deployment.md "Test hosts"). This kernel has no
// netem (and no fq, whose departure times a BPF program could set), so the datagrams that cross the test network's
// bridge are queued to user space (iptables NFQUEUE in the bridge's namespace, tests/integration/test-network
// `delay`) and each is let through after its own delay, drawn uniformly from [mean − jitter, mean + jitter]: with a
// jitter the datagrams overtake each other, as on a real path whose delay varies.
//
//   landsim-link-delay QUEUE MEAN_MS JITTER_MS [SEED]
//
// Prints "ready" once the queue is bound; on SIGTERM or SIGINT, lets the waiting datagrams through, prints how many
// it delayed, and exits 0.
#include <arpa/inet.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <time.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t stopping = 0;
void stop(int) { stopping = 1; }

// A datagram held back: its queue id and when it may go.
struct Held {
  Clock::time_point release;
  uint32_t id;
  bool operator>(const Held& o) const { return release > o.release; }
};

struct Delay {
  std::mt19937_64 random;
  std::uniform_real_distribution<double> ms;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held;
  long long delayed = 0;
};

int on_datagram(nfq_q_handle*, nfgenmsg*, nfq_data* data, void* self) {
  auto& d = *static_cast<Delay*>(self);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(data);
  if (header == nullptr) return 0;
  const auto wait = std::chrono::duration<double, std::milli>(d.ms(d.random));
  d.held.push({Clock::now() + std::chrono::duration_cast<Clock::duration>(wait), ntohl(header->packet_id)});
  ++d.delayed;
  return 0;
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "landsim-link-delay: %s: %s\n", what.c_str(), std::strerror(errno));
  std::exit(1);
}

double number(const char* text, const char* name) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || v < 0) {
    std::fprintf(stderr, "landsim-link-delay: %s '%s': a number of milliseconds ≥ 0\n", name, text);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: landsim-link-delay QUEUE MEAN_MS JITTER_MS [SEED]\n");
    return 2;
  }
  const auto queue = static_cast<uint16_t>(std::atoi(argv[1]));
  const double mean = number(argv[2], "MEAN_MS"), jitter = number(argv[3], "JITTER_MS");
  if (jitter > mean) {
    std::fprintf(stderr, "landsim-link-delay: JITTER_MS %g exceeds MEAN_MS %g\n", jitter, mean);
    return 2;
  }
  Delay d{std::mt19937_64(argc == 5 ? std::strtoull(argv[4], nullptr, 10) : 15u),
          std::uniform_real_distribution<double>(mean - jitter, mean + jitter),
          {}};

  nfq_handle* handle = nfq_open();
  if (handle == nullptr) fail("nfq_open");
  nfq_q_handle* q = nfq_create_queue(handle, queue, &on_datagram, &d);
  if (q == nullptr) fail("binding queue " + std::to_string(queue));
  // Only the verdict is needed: no payload is copied to user space.
  if (nfq_set_mode(q, NFQNL_COPY_META, 0) < 0) fail("nfq_set_mode");
  // Room for every datagram of the delay window (a run sends thousands a second); the kernel drops beyond it.
  if (nfq_set_queue_maxlen(q, 1 << 16) < 0) fail("nfq_set_queue_maxlen");
  const int fd = nfq_fd(handle);
  int buffer = 8 << 20;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &buffer, sizeof buffer);

  std::signal(SIGTERM, stop);
  std::signal(SIGINT, stop);
  std::printf("ready: queue %u, %g ms ± %g ms\n", queue, mean, jitter);
  std::fflush(stdout);

  std::vector<char> packet(64 * 1024);
  while (!stopping) {
    const Clock::time_point now = Clock::now();
    while (!d.held.empty() && d.held.top().release <= now) {
      nfq_set_verdict(q, d.held.top().id, NF_ACCEPT, 0, nullptr);
      d.held.pop();
    }
    auto wait = std::chrono::nanoseconds(std::chrono::milliseconds(100));
    if (!d.held.empty()) wait = std::min(wait, std::chrono::nanoseconds(d.held.top().release - now));
    const timespec timeout{0, static_cast<long>(wait.count())};
    pollfd p{fd, POLLIN, 0};
    if (ppoll(&p, 1, &timeout, nullptr) <= 0) continue;
    const ssize_t n = recv(fd, packet.data(), packet.size(), MSG_DONTWAIT);
    if (n > 0) nfq_handle_packet(handle, packet.data(), static_cast<int>(n));
    else if (n < 0 && errno == ENOBUFS)
      std::fprintf(stderr, "landsim-link-delay: the kernel dropped queued datagrams (socket buffer full)\n");
  }
  for (; !d.held.empty(); d.held.pop()) nfq_set_verdict(q, d.held.top().id, NF_ACCEPT, 0, nullptr);
  nfq_destroy_queue(q);
  nfq_close(handle);
  std::printf("delayed %lld datagrams\n", d.delayed);
  return 0;
}
