#include "landsim/dds/service.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/cfg/env.h>

#include <atomic>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <thread>

#include "landsim/dds/readiness.hpp"

namespace landsim::dds {

namespace {

// A service that leaves on its own (its orchestrator gone, its role owned by another) has nothing left to do but
// end. Its orchestrator, killed, may have held one of the shared-memory transport's interprocess mutexes, which
// survive their owner: a middleware thread that waits for it a second gets Boost's "Interprocess mutex timeout when
// locking … owner died" thrown where nothing catches it, and the process would abort. Leaving, it ends with its
// leaving code instead, saying what happened (docs/runtime.md "Behaviour under trouble"). Otherwise terminate() is
// what it was.
std::atomic<int> g_leaving{0};
std::string g_name;
std::terminate_handler g_default_terminate = nullptr;

[[noreturn]] void on_terminate() {
  if (const int code = g_leaving.load()) {
    std::string what = "no exception";
    try {
      if (auto e = std::current_exception()) std::rethrow_exception(e);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
      what = "an exception of another type";
    }
    std::cerr << g_name << ": the middleware failed while leaving (" << what << "); exit " << code << std::endl;
    std::_Exit(code);
  }
  if (g_default_terminate) g_default_terminate();
  std::abort();
}

}  // namespace

ServiceOptions parse_service_options(int argc, char** argv, const std::string& role) {
  spdlog::cfg::load_env_levels();  // SPDLOG_LEVEL, which `landsim run --log-level` sets for the services it starts
  ServiceOptions o;
  o.name = role;
  o.role = role_named(role).value();
  CLI::App app{"landsim service: " + role + " (started by `landsim run`, or by hand: docs/topic-contract.md)"};
  app.add_option("--domain", o.domain, "the run's DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--scenario", o.scenario, "the run's scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("--name", o.name, "name in events and messages");
  app.add_option("--out", o.out, "the run folder");
  app.add_option("--vehicles", o.vehicles, "vehicle ids served by this process, comma-separated (default: all)");
  app.add_option("--run", o.run, "the run id (default: the run of the domain's orchestrator)");
  app.add_option("--resume", o.resume, "start from this checkpoint folder (RUN/checkpoints/K)")->check(CLI::ExistingDirectory);
  app.add_option("--secure", o.secure, "DDS Security with this role's certificate of the folder (docs/security.md)")
      ->check(CLI::ExistingDirectory);
  if (o.role == Role::ship)
    app.add_option("--replay", o.replay, "publish the ship's states recorded in this run folder's recording.db")
        ->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  return o;
}

Service::Service(const ServiceOptions& options)
    : options_(options),
      participant_(options.domain, Member::me(options.role, options.name, options.run, options.vehicles),
                   {options.secure, role_name(options.role)}),
      grants_(participant_),
      events_(participant_) {
  install_signal_handlers();
  g_name = options.name;
  if (!g_default_terminate) g_default_terminate = std::set_terminate(on_terminate);
  std::lock_guard<std::mutex> lock(participant_.mutex());
  participant_.watch([this](const Notice& n) { on_notice(n); });
}

void Service::leave(int code, const std::string& why) {
  if (stop_ || exit_code_) return;  // the run has ended (a stop grant), or we leave already
  std::cerr << options_.name << ": " << why << "; leaving" << std::endl;
  stop_reason_ = why;
  exit_code_ = code;
  g_leaving.store(code);
  request_stop();
}

void Service::watch_orchestrator() {
  const auto o = participant_.roster().owner(Role::orchestrator);
  if (!o || o->pid == orchestrator_watched_) return;
  orchestrator_watched_ = o->pid;
  orchestrator_watch_.watch(*o, "landsim", [this, who = o->describe()] {
    // A stop grant written just before its end may still be on its way: it, not the end, says how the run ended.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    {
      std::lock_guard<std::mutex> lock(participant_.mutex());
      take_grants();
      leave(5, "the run's orchestrator is gone: " + who + " ended");
    }
    participant_.notify();
  });
}

void Service::on_notice(const Notice& n) {
  const bool me = n.who.pid == participant_.roster().me().pid && n.who.since == participant_.roster().me().since;
  if (n.kind == Notice::Kind::duplicate && me)
    leave(6, "another process owns this role in the run: " + n.owner.describe());
  else if (n.kind == Notice::Kind::gone && n.who.role == Role::orchestrator) {
    // Its stop grant came before it left (it waits for our acknowledgement): taken first, it says how the run
    // ended — a service that looks at its grants only every few ms (the recorder) would otherwise miss it.
    take_grants();
    leave(5, "the run's orchestrator is gone: " + n.text());
  }
  else if (n.kind == Notice::Kind::unreachable)  // nobody of the run can reach us, nor we them
    leave(5, n.text());
  else
    std::cerr << options_.name << ": " << n.text() << std::endl;
}

void Service::event(unsigned vehicle, long long step, double t, const std::string& kind, const std::string& text) {
  landsim::msg::Event e;
  e.vehicle(vehicle);
  e.step(step);
  e.t(t);
  e.source(options_.name.substr(0, 32));
  e.kind(kind.substr(0, 32));
  e.text(text.substr(0, 256));
  events_.write(e);
}

bool Service::events_reach_orchestrator(std::chrono::milliseconds timeout) {
  const bool matched = participant_.wait_until(
      [&] {
        for (const auto& id : events_.matched_participants())
          if (participant_.roster().owns(id, Role::orchestrator)) return true;
        return false;
      },
      timeout);
  return matched && events_.acknowledged(timeout);
}

void Service::announce_ready(const Topology& run) {
  const Readiness readiness(participant_.endpoints(), options_.role, run, participant_.roster());
  const auto matched = [&] {
    take_grants();
    return stopping() || readiness.matched();
  };
  while (!participant_.wait_until(matched, std::chrono::seconds(10)) && !stopping()) {
    std::lock_guard<std::mutex> lock(participant_.mutex());
    std::cerr << options_.name << ": waiting for the run's other services on domain " << options_.domain << ": "
              << readiness.waiting_for() << std::endl;
  }
  if (stopping()) return;
  // With --vehicles, the vehicles after the role ("plant 1,2"): the orchestrator waits until they are all served.
  event(0, -1, 0.0, "ready", role_name(options_.role) + (options_.vehicles.empty() ? "" : " " + options_.vehicles));
}

void Service::take_grants() {
  watch_orchestrator();
  for (const auto& g : grants_.pending()) {
    step_max_ = std::max<long long>(step_max_, g.step_max());
    checkpoint_ = g.checkpoint();
    sealed_ = g.sealed();
    if (g.stop()) {
      stop_ = true;
      stop_reason_ = g.reason();
    }
  }
  grants_.pending().clear();
}

bool Service::wait(const std::function<bool()>& ready) {
  bool result = false;
  participant_.wait_until(
      [&] {
        take_grants();
        if (stopping()) return true;
        result = ready();
        return result;
      },
      std::chrono::hours(24 * 365));
  return result && !stopping();
}

void Service::serve(const std::function<bool()>& ready, const std::function<bool()>& turn, bool on_arrival) {
  bool stop = false;  // what ready() found, for the turn it lets run (turns follow their ready() under the lock)
  participant_.serve(
      [&] {
        take_grants();
        stop = stopping();
        return stop || ready();
      },
      [&] { return !stop && turn(); }, on_arrival);
}

}  // namespace landsim::dds
