#pragma once
// The one service runtime (docs/architecture.md "libs/dds"): a participant on the run's domain from the project's XML
// profile (loopback only), its topics, and one condition every endpoint signals when something arrives, so a service
// waits without spinning. SIGINT/SIGTERM end the wait cleanly. The participant tells who it is in its user data
// (member.hpp) and keeps the roster of the domain from discovery (roster.hpp): its readers take only the run's
// samples.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "landsim/dds/endpoint.hpp"
#include "landsim/dds/member.hpp"
#include "landsim/dds/roster.hpp"
#include "landsim/dds/security.hpp"
#include "landsim/dds/topics.hpp"

namespace landsim::dds {

// The profile file: $LANDSIM_DDS_PROFILE, else deploy/dds/landsim.xml of the source tree.
std::string profile_file();

// The DDS names of the topics and their types (docs/topic-contract.md "ROS 2 names"): landsim's own
// ("landsim/vehicle_state", "landsim::msg::VehicleState", keyed by vehicle), or with LANDSIM_DDS_NAMING=ros2 (what
// `landsim run --ros2` sets for every process it starts) the ROS 2 ones — "rt/landsim/vehicle_state",
// "landsim::msg::dds_::VehicleState_", without a key, as a ROS 2 node's topics are. One naming for a whole domain.
bool ros2_naming();
std::string dds_topic_name(const std::string& topic);
std::string dds_type_name(const std::string& type);

// Types at run time (docs/topic-contract.md): with LANDSIM_DDS_TYPE_INFORMATION=1 (what `landsim run
// --type-information` sets for every process it starts), discovery carries each topic's TypeInformation and every
// participant runs a TypeLookup server, so that a Fast DDS dynamic-type tool decodes the topics without our IDL.
// Off by default: Cyclone DDS 0.10 (and, by the same parameter, any XTypes 1.3 implementation) rejects the
// discovery data of an endpoint that carries Fast DDS 2.9's TypeInformation, and would see none of the run's topics.
bool type_information();

// Installs SIGINT/SIGTERM handlers (once per process); stop_requested() tells whether one arrived.
void install_signal_handlers();
bool stop_requested();
// The process stops as on a signal (a service leaving on an error of its own).
void request_stop();

// A free domain id (10…229), reserved for this process by flock on /tmp/landsim-domain-N.lock until it exits
// (docs/runtime.md: parallel runs and tests never cross).
int reserve_domain();

// A writer or reader of the domain that discovery told of (`landsim topics`).
struct SeenEndpoint {
  ParticipantId participant;
  std::string topic, type;
  Direction direction;
};

class Participant {
 public:
  // A process of a run (or a tool: a Member without a role); with a Security's folder: authenticated,
  // access-controlled and encrypted as its identity (security.hpp).
  Participant(int domain, const Member& me, const Security& security = {});
  // A tool's participant: no role, no run (it reads; what it writes on the run's topics is refused).
  Participant(int domain, const std::string& name, const Security& security = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const std::string& name() const { return name_; }
  int domain() const { return domain_; }

  template <class T>
  eprosima::fastdds::dds::Topic* topic() {
    return topic_for(Topic<T>::name, Topic<T>::described, [] { return new typename Topic<T>::PubSub(); });
  }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }

  // Endpoints call this when data or a match arrives: on the middleware's thread, it looks at the predicate of each
  // thread blocked in wait_until() and wakes only those it now holds for (issue 14: the plant and the autopilot
  // need two samples a frame each, and a wake-up for the first, only to sleep again, cost some 35 us of CPU).
  // arrival: a reader's data (on_data_available), on whose thread serve()'s turn may run.
  void notify(bool arrival = false);
  // Waits until ready() holds, a signal asks to stop, or the timeout passes; returns ready(). ready() runs with the
  // lock held, on this thread or, while this one is blocked, on the thread of the sample that arrived (notify): it
  // may move samples out of the readers' stores, but neither write nor block. Once it held, it is not asked again.
  bool wait_until(const std::function<bool()>& ready, std::chrono::milliseconds timeout);
  // From now on wait_until() looks at ready() every `period` instead of at every arrival: for a process outside
  // the lockstep's critical path (the recorder, the orchestrator), whose thread a sample woke up to three times
  // a frame (issue 14, docs/performance.md "Where a frame's time goes"); the samples then come in batches.
  void poll_every(std::chrono::microseconds period) { poll_ = period; }
  // The lock the endpoints' stores use (one per participant: the wait's predicate reads them).
  std::mutex& mutex() { return mutex_; }

  // A service's loop (issue 14, docs/performance.md "Turns on arrival"): turn() each time ready() holds, until turn()
  // returns false, ready() or turn() throws (serve() rethrows it) or a signal asks to stop. ready() is a predicate
  // of wait_until(). With on_arrival, the turn runs on the middleware's thread of the sample that made ready()
  // true instead of waking this one (a hop of the frame 16-35 us shorter on this machine, landsim-dds-ping); such
  // a turn must not wait (wait_until() throws there) and what it writes but cannot send at once (a full history)
  // is sent by this thread (Writer's backlog). Turns never overlap; this thread also runs them when a wake-up
  // finds ready() true (a match, a timer: every 100 ms). Held batches go out after every turn.
  void serve(const std::function<bool()>& ready, const std::function<bool()>& turn, bool on_arrival);
  // Whether this thread is running serve()'s turn for an arrival (a middleware thread: it must not block).
  static bool in_arrival_turn();
  // A writer's samples that could not go during an arrival's turn (Writer::write): the serving thread sends them
  // (flush(), which may block) before it lets another turn run on arrival.
  struct Backlog {
    virtual ~Backlog() = default;
    virtual void flush() = 0;
  };
  void backlogged(Backlog* b);
  void release_backlog(Backlog* b);

  // A batch writer (endpoints.hpp) holds what a service writes in one turn of its loop until the service waits
  // again: wait_until() first sends every held batch (issue 14: one sample a turn for every vehicle). Only from
  // the thread that waits, as the batch writers are.
  struct Held {
    virtual ~Held() = default;
    virtual void send() = 0;
  };
  void hold(Held* h) { held_.push_back(h); }
  void release_held(Held* h) { held_.erase(std::remove(held_.begin(), held_.end(), h), held_.end()); }
  // Sends every held batch now (wait_until does; outside the lock, as every write).
  void send_held() {
    for (Held* h : held_) h->send();
  }

  // The writers and readers of this participant (each adds itself while it lives), for the readiness checks.
  void attach(const Endpoint* e);
  void detach(const Endpoint* e);
  const std::vector<const Endpoint*>& endpoints() const { return endpoints_; }

  // Who is on the domain; only with the lock held.
  Roster& roster() { return roster_; }
  // Discovery's news (participant.cpp's listener), with the lock held.
  void arrived(const ParticipantId& id, const std::optional<Member>& member);
  void departed(const ParticipantId& id, Departure how);
  // A tool's participant (a Member without a role: `landsim topics`) keeps every writer and reader discovery has
  // told of and not of its end, by GUID; a process of the run keeps none. Under a lock of their own, never the
  // participant's: discovery's thread takes no lock a thread of ours holds while it calls into Fast DDS.
  std::map<std::string, SeenEndpoint> seen_endpoints() const;
  void seen(const std::string& guid, std::optional<SeenEndpoint> endpoint);  // nullopt: it is gone
  // Hands the roster's notices to the watcher, when there is one (else they wait for roster().take_notices()).
  void dispatch();
  // With the lock held; what came before the watcher (discovery may be done by then) goes to it at once.
  void watch(std::function<void(const Notice&)> watcher) {
    watcher_ = std::move(watcher);
    dispatch();
  }

 private:
  eprosima::fastdds::dds::Topic* topic_for(const char* name, bool described,
                                           const std::function<eprosima::fastdds::dds::TopicDataType*()>& make);
  class Listener;
  std::string name_;
  int domain_;
  Roster roster_;
  std::unique_ptr<Listener> listener_;
  std::function<void(const Notice&)> watcher_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<const Endpoint*> endpoints_;
  std::vector<Held*> held_;
  const bool keeps_endpoints_;
  std::map<std::string, SeenEndpoint> seen_;
  mutable std::mutex seen_mutex_;
  std::mutex mutex_;
  std::condition_variable cv_;
  // A thread blocked in wait_until(): its predicate, whether an arrival found it true, or found it throwing (the
  // waiter then asks it again on its own thread). Under the lock.
  struct Waiter {
    const std::function<bool()>* ready;
    bool held = false;
    bool ask_again = false;
  };
  std::vector<Waiter*> waiters_;
  // serve()'s loop while it runs (under the lock): whose turn runs (busy), whether a wake-up found ready() true for
  // the serving thread (due), whether it has ended (finished, with what a turn threw).
  struct Serving {
    const std::function<bool()>* ready;
    const std::function<bool()>* turn;
    bool on_arrival;
    bool busy = false, due = false, finished = false;
    std::exception_ptr error;
  };
  Serving* serving_ = nullptr;
  void run_turns(std::unique_lock<std::mutex>& lock, bool asked);
  void flush_backlog();
  std::mutex backlog_mutex_;  // not the participant's: a turn writes without it
  std::vector<Backlog*> backlog_;
  std::atomic<bool> has_backlog_{false};
  std::chrono::microseconds poll_{0};  // 0: woken by the arrival that makes a waiter's predicate true
};

}  // namespace landsim::dds
