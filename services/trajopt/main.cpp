// landsim-trajopt (docs/architecture.md "Processes": trajopt answers requests by request id from any process, any time;
// one process serves all vehicles). Reads landsim/optimization_request, answers on landsim/optimization_reply:
// ship_guidance (docs/specification.md §14) at once on this loop, glideslope_capture (§11), identify_criterion (§12)
// and desired_trajectory (§13, of the --scenario's vehicles) on worker threads with progress replies. Every request is
// checked and caught on its own: a bad one gets an error reply naming the field, and the service answers the next.
// Needs no run: started by hand or by `landsim optimize`; with --scenario it is part of that run (`landsim run` starts
// it when a vehicle is anthropocentric) and announces ready like every service.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <thread>

#include "landsim/dds/service.hpp"
#include "landsim/sim/aircraft_file.hpp"
#include "landsim/sim/scenario.hpp"
#include "named_parameters.hpp"
#include "problems.hpp"
#include "run_topology.hpp"
#include "work_queue.hpp"

using namespace landsim;
using namespace landsim::trajopt;

namespace {

struct Options {
  int domain = 0;
  std::string name = "trajopt";
  std::string aircraft = LANDSIM_DEFAULT_AIRCRAFT;
  std::string configuration = "approach_flaps20";
  int workers = 2;
  std::string scenario;  // the run this process is part of, for desired_trajectory (empty: none, that kind is refused)
  std::string run;       // its id (empty: the run of the domain's orchestrator)
  std::string secure;    // a secure run's certificates folder (docs/security.md)
};

Options parse_options(int argc, char** argv) {
  Options o;
  CLI::App app{"landsim-trajopt: the trajectory optimizer service (docs/trajopt.md)"};
  app.add_option("--domain", o.domain, "DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--name", o.name, "name in messages");
  app.add_option("--aircraft", o.aircraft, "aircraft YAML flown by glideslope_capture and identify_criterion")
      ->check(CLI::ExistingFile);
  app.add_option("--configuration", o.configuration, "the aircraft's configuration");
  app.add_option("--workers", o.workers, "threads for the long requests")->check(CLI::Range(1, 64));
  app.add_option("--scenario", o.scenario, "the run's scenario: part of that run, its vehicles' desired_trajectory")
      ->check(CLI::ExistingFile);
  app.add_option("--run", o.run, "the run id (default: the run of the domain's orchestrator)");
  app.add_option("--secure", o.secure, "DDS Security with the trajopt certificate of the folder (docs/security.md)")
      ->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  return o;
}

struct Cancelled {};

// A request's first reply: the short ones answered at once; the long ones checked here (a bad one is refused at once)
// and `job` set to solve it on a worker.
Reply accept(const Request& q, const Models& models, const std::string& name, Job& job) {
  if (q.request_id().size() == 0) throw RequestError("request_id: empty");
  if (q.kind() == "ping") return reply_to(q, "ok", name);  // a requester's check that we answer
  if (q.kind() == "ship_guidance") return answer_ship_guidance(q);
  if (q.kind() == "glideslope_capture") job = plan_glideslope_capture(q, models);
  else if (q.kind() == "identify_criterion") job = plan_identify_criterion(q, models);
  else if (q.kind() == "desired_trajectory") job = plan_desired_trajectory(q, models);
  else if (q.kind() == "pilot_regulator") job = plan_pilot_regulator(q, models);
  else throw RequestError("kind: unknown '" + q.kind().to_string() +
                          "' (ship_guidance | glideslope_capture | identify_criterion | desired_trajectory | "
                          "pilot_regulator)");
  return reply_to(q, "progress", "accepted");
}

}  // namespace

int main(int argc, char** argv) try {
  const Options options = parse_options(argc, argv);
  const airframe::Aircraft aircraft = sim::load_aircraft(options.aircraft);
  // Loaded whole before serving, so a bad file stops the service with its file, line and field (docs/architecture.md).
  const std::optional<sim::Scenario> scenario =
      options.scenario.empty() ? std::nullopt : std::optional(sim::load_scenario(options.scenario));
  const Models models{&aircraft, &aircraft.configuration(options.configuration), scenario ? &*scenario : nullptr};
  landsim::dds::Service service({.domain = options.domain, .scenario = options.scenario, .name = options.name,
                                 .out = {}, .vehicles = {}, .run = options.run, .secure = options.secure,
                                 .role = landsim::dds::Role::trajopt, .resume = {}, .replay = {}});
  landsim::dds::Participant& participant = service.participant();
  landsim::dds::Reader<landsim::msg::OptimizationRequest> requests(participant);
  landsim::dds::Writer<landsim::msg::OptimizationReply> replies(participant);
  // Part of a run: ready once the run's other services are matched — announced beside the serving, since trajopt
  // answers whoever asks at any time (a run's autopilot asks before the run is ready, a test with no run at all).
  std::thread announcer;
  if (scenario) announcer = std::thread([&] { service.announce_ready(services::run_topology(*scenario)); });
  struct Join {
    std::thread& t;
    ~Join() {  // also when the service leaves on an error: the announcer stops as on a signal
      landsim::dds::request_stop();
      if (t.joinable()) t.join();
    }
  } join{announcer};

  const auto send = [&](Reply r, const std::chrono::steady_clock::time_point& start) {
    r.compute_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    replies.write(r);
  };
  // Any failure of one request becomes its error reply; nothing escapes to take the service down.
  const auto answer = [&](const Request& q, const std::function<Reply()>& solve) {
    const auto start = std::chrono::steady_clock::now();
    try {
      send(solve(), start);
    } catch (const Cancelled&) {
      spdlog::info("{}: request '{}' cancelled (stopping)", options.name, q.request_id().c_str());
    } catch (const std::exception& e) {
      spdlog::warn("{}: request '{}' from '{}' ({}): {}", options.name, q.request_id().c_str(), q.requester().c_str(), q.kind().c_str(), e.what());
      try {
        send(reply_to(q, "error", e.what()), start);
      } catch (const std::exception& e2) {
        spdlog::error("{}: cannot reply to '{}': {}", options.name, q.request_id().c_str(), e2.what());
      }
    }
  };
  const Progress progress = [&](Reply& r) {
    if (landsim::dds::stop_requested()) throw Cancelled{};
    replies.write(r);
  };

  WorkQueue workers(options.workers);
  spdlog::info("{}: serving optimization requests on domain {} ({} workers, aircraft {}, scenario {})", options.name,
               options.domain, options.workers, aircraft.name, scenario ? options.scenario : "none");
  std::deque<Request> batch;
  while (!landsim::dds::stop_requested()) {
    participant.wait_until([&] {
      batch.swap(requests.pending());
      return !batch.empty();
    }, std::chrono::seconds(1));
    for (const Request& q : batch) {
      Job job;
      answer(q, [&] { return accept(q, models, options.name, job); });
      if (job) workers.push([&answer, &progress, q, job] { answer(q, [&] { return job(progress); }); });
    }
    batch.clear();
  }
  spdlog::info("{}: stopping", options.name);
  return service.exit_code();
} catch (const std::exception& e) {
  spdlog::error("landsim-trajopt: {}", e.what());
  return 1;
}
