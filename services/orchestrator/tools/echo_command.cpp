#include "echo_command.hpp"

#include <functional>
#include <iostream>
#include <map>
#include <type_traits>

#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/participant.hpp"
#include "topic_json.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

namespace {

template <class T, class = void>
struct HasVehicle : std::false_type {};
template <class T>
struct HasVehicle<T, std::void_t<decltype(std::declval<const T&>().vehicle())>> : std::true_type {};

// Wire: the topic read — T's own, or the lockstep's batch of T (its items printed one by one).
template <class T, class Wire = T>
int echo_topic(dds::Participant& p, const EchoOptions& o) {
  dds::Reader<T, Wire> reader(p, "echo");  // best effort (deploy/dds/landsim.xml)
  std::deque<T> batch;
  long seen = 0, printed = 0;
  while (!dds::stop_requested() && (o.count == 0 || printed < o.count)) {
    p.wait_until([&] { return !reader.pending().empty(); }, std::chrono::milliseconds(200));
    {
      std::lock_guard<std::mutex> lock(p.mutex());
      batch.swap(reader.pending());
    }
    for (const T& m : batch) {
      if constexpr (HasVehicle<T>::value)
        if (o.vehicle > 0 && m.vehicle() != static_cast<unsigned>(o.vehicle)) continue;
      if (seen++ % o.every != 0) continue;
      std::cout << to_json(m).dump(-1, ' ', false, TopicJson::error_handler_t::replace) << '\n';
      if (o.count > 0 && ++printed >= o.count) break;
    }
    batch.clear();
    std::cout.flush();
  }
  return 0;
}

using Echo = std::function<int(dds::Participant&, const EchoOptions&)>;

template <class T>
std::pair<const std::string, Echo> entry() {
  return {dds::Topic<T>::name, &echo_topic<T>};
}
// A per-vehicle type of the lockstep: read from the run's batches (docs/topic-contract.md "Batches"), so that
// watching never makes a service write the per-vehicle view; under either name.
template <class T>
std::pair<const std::string, Echo> batched(bool batch_name) {
  using Batch = typename dds::BatchOf<T>::type;
  return {batch_name ? dds::Topic<Batch>::name : dds::Topic<T>::name, &echo_topic<T, Batch>};
}

}  // namespace

int echo(const EchoOptions& o) {
  static const std::map<std::string, Echo> topics{
      batched<msg::VehicleState>(false), batched<msg::AirData>(false), batched<msg::Controls>(false),
      batched<msg::VehicleState>(true), batched<msg::AirData>(true), batched<msg::Controls>(true), entry<msg::VehicleEnd>(),
      batched<msg::ShipState>(false), batched<msg::ShipState>(true), entry<msg::Event>(),     entry<msg::StepGrant>(), entry<msg::RunConfig>(),
      entry<msg::Summary>(),      entry<msg::ServiceLog>(),
      {dds::Topic<msg::Progress>::name, &echo_topic<msg::VehicleStep, msg::Progress>}};  // the plant's, item by item
  const std::string name = o.topic.rfind("landsim/", 0) == 0 ? o.topic : "landsim/" + o.topic;
  const auto it = topics.find(name);
  if (it == topics.end()) {
    std::string known;
    for (const auto& [topic, e] : topics) known += (known.empty() ? "" : ", ") + topic.substr(8);
    throw UsageError("no topic '" + o.topic + "' to echo (the topics: " + known + ")");
  }
  dds::install_signal_handlers();
  dds::Participant p(o.domain, dds::Member::me(std::nullopt, "echo", ""));
  return it->second(p, o);
}

}  // namespace landsim::orchestrator
