// The DDS latency floor of this machine, measured with the run's own runtime, transport and QoS: a ping
// process writes a VehicleState, a pong process answers each with a Controls, each as the lockstep sends them
// (a batch of one, endpoints.hpp BatchWriter; each answers on the arrival's thread, as the lockstep's services do:
// Participant::serve); round trips are timed.
// Usage: landsim-dds-ping pong DOMAIN | landsim-dds-ping ping DOMAIN COUNT
#include <algorithm>
#include <thread>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "landsim/dds/endpoints.hpp"

using namespace landsim;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s pong DOMAIN | ping DOMAIN COUNT\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  const int domain = std::stoi(argv[2]);
  landsim::dds::install_signal_handlers();
  // As the plant (ping: states) and an autopilot (pong: controls) of a run of their own: the roster takes what
  // they write only from the roles that write it (libs/dds roster.hpp).
  using landsim::dds::Role;
  landsim::dds::Participant p(domain, landsim::dds::Member::me(mode == "pong" ? Role::autopilot : Role::plant, mode,
                                                               "dds-ping"));
  if (mode == "pong") {
    landsim::dds::BatchReader<landsim::msg::VehicleState> in(p);
    landsim::dds::BatchWriter<landsim::msg::Controls> out(p);
    std::deque<landsim::msg::VehicleState> batch;
    // As the lockstep's services answer: on the arrival's thread (Participant::serve).
    p.serve([&] { return !in.pending().empty(); },
            [&] {
              {
                std::lock_guard<std::mutex> lock(p.mutex());
                batch.swap(in.pending());
              }
              for (auto& s : batch) {
                landsim::msg::Controls c;
                c.vehicle(s.vehicle());
                c.step(s.step());
                out.write(c);
              }
              batch.clear();
              return true;
            },
            true);
    return 0;
  }
  const int count = argc > 3 ? std::stoi(argv[3]) : 2000;
  landsim::dds::BatchWriter<landsim::msg::VehicleState> out(p);
  landsim::dds::BatchReader<landsim::msg::Controls> in(p);
  if (!p.wait_until([&] { return out.matched() >= 1 && in.matched() >= 1; }, std::chrono::seconds(20))) {
    std::fprintf(stderr, "ping: no pong on domain %d\n", domain);
    return 1;
  }
  // 100 warm-up round trips. The pong's writer may match this reader later than this writer matched the pong (over
  // delayed links, by several round trips): until it has, its replies are lost, and warm-up round trips are resent
  // for up to 20 s. The ping too takes each reply on the arrival's thread and sends the next from there, so that a
  // round trip is two hops as the lockstep makes them (Participant::serve), neither waking a thread of its own.
  const auto give_up = Clock::now() + std::chrono::seconds(20);
  std::vector<double> rtt;
  int i = -100;  // the round trip in flight (negative: a warm-up one)
  auto t0 = Clock::now();
  bool got = false, lost = false;
  const auto send = [&] {
    landsim::msg::VehicleState s;
    s.vehicle(1);
    s.step(i);
    t0 = Clock::now();
    out.write(s);
  };
  send();
  p.serve(
      [&] {
        for (auto& c : in.pending()) got = got || c.step() == i;
        in.pending().clear();
        return got || Clock::now() - t0 > std::chrono::seconds(i < 0 ? 1 : 5);
      },
      [&] {
        const auto now = Clock::now();
        if (!got && i < 0 && now < give_up) {
          send();  // a warm-up reply lost: again
          return true;
        }
        if (!got) return !(lost = true);
        if (i >= 0) rtt.push_back(std::chrono::duration<double, std::micro>(now - t0).count());
        got = false;
        if (++i >= count) return false;
        send();
        return true;
      },
      true);
  if (lost || rtt.size() < static_cast<size_t>(count)) {
    std::fprintf(stderr, "ping: round trip %d lost\n", i);
    return 1;
  }
  std::sort(rtt.begin(), rtt.end());
  std::printf("dds_round_trip_us p50 %.1f p90 %.1f p99 %.1f (n = %zu)\n", rtt[rtt.size() / 2], rtt[rtt.size() * 9 / 10],
              rtt[rtt.size() * 99 / 100], rtt.size());
  return 0;
}
