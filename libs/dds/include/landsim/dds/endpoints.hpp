#pragma once
// Typed writers and readers of the run's topics, with the QoS of their profile in deploy/dds/landsim.xml.
// A reader takes every arriving sample into a queue guarded by the participant's lock and wakes the
// participant's waiters; a service moves the samples out inside its wait predicate (which holds the lock). A
// reader takes only the run's samples (roster.hpp): one from a participant not discovered yet waits until the
// roster knows who wrote it; one from a writer the roster refuses is dropped, and a notice names the writer.
// The lockstep's per-vehicle types travel in batches (issue 14, docs/topic-contract.md "Batches"): a BatchWriter
// sends one sample a turn with every vehicle's, a BatchReader hands them out one vehicle's at a time.
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <utility>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "landsim/dds/participant.hpp"

namespace landsim::dds {

// The participants at the other end of an endpoint's matches (the participant's lock guards it).
class MatchedParticipants {
 public:
  void update(const eprosima::fastdds::dds::InstanceHandle_t& handle, int change) {
    eprosima::fastrtps::rtps::GUID_t guid;
    eprosima::fastrtps::rtps::iHandle2GUID(guid, handle);
    ParticipantId id;
    std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), id.begin());
    if (change > 0) ++count_[id];
    else if (change < 0 && count_.count(id) && --count_[id] <= 0) count_.erase(id);
  }
  std::vector<ParticipantId> ids() const {
    std::vector<ParticipantId> out;
    for (const auto& [id, n] : count_) out.push_back(id);
    return out;
  }

 private:
  std::map<ParticipantId, int> count_;
};

template <class T>
class Writer : public eprosima::fastdds::dds::DataWriterListener, public Endpoint, private Participant::Backlog {
 public:
  explicit Writer(Participant& p) : p_(p) {
    eprosima::fastdds::dds::DataWriterQos qos = eprosima::fastdds::dds::DATAWRITER_QOS_DEFAULT;
    if (p.publisher()->get_datawriter_qos_from_profile(Topic<T>::profile, qos) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("no data_writer profile '") + Topic<T>::profile + "' in " + profile_file());
    writer_ = p.publisher()->create_datawriter(p.template topic<T>(), qos, this);
    if (!writer_) throw std::runtime_error(std::string("cannot create a writer of ") + Topic<T>::name);
    p_.attach(this);
  }
  ~Writer() override {
    p_.release_backlog(this);
    p_.detach(this);
    p_.publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // A full history of unacknowledged samples (a reader that lags, e.g. the recorder) blocks the write for the
  // profile's max_blocking_time; the writer then tries again — backpressure, not an error — for a minute. In a
  // turn on arrival (Participant::serve) it does not try again: the middleware's thread that would wait is the one
  // that takes the acknowledgements. The sample is kept, with every later one, for the serving thread to send.
  void write(T& sample) {
    if (Participant::in_arrival_turn()) {
      if (backlog_.empty() && writer_->write(&sample)) return;
      if (backlog_.empty()) p_.backlogged(this);
      backlog_.push_back(sample);
      return;
    }
    flush();
    send(sample);
  }
  // The samples kept back, now (the serving thread; may block).
  void flush() override {
    for (; !backlog_.empty(); backlog_.pop_front()) send(backlog_.front());
  }
  // Waits until every matched reader has acknowledged what was written (a stop grant before the process leaves).
  bool acknowledged(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t wait(std::chrono::duration<double>(timeout).count());
    return writer_->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK;
  }
  const char* topic() const override { return Topic<T>::name; }
  Direction direction() const override { return Direction::write; }
  int matched() const override { return matched_.load(); }
  std::vector<ParticipantId> matched_participants() const override { return peers_.ids(); }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(p_.mutex());
      peers_.update(s.last_subscription_handle, s.current_count_change);
    }
    matched_.store(s.current_count);
    p_.notify();
  }

 private:
  void send(T& sample) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (!writer_->write(&sample))
      if (stop_requested() || std::chrono::steady_clock::now() > give_up)
        throw std::runtime_error(std::string("write to ") + Topic<T>::name + " failed (no reader took the samples)");
  }
  Participant& p_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
  MatchedParticipants peers_;
  std::deque<T> backlog_;  // written in a turn on arrival, not sent yet
};

// Wire: the topic's type — T itself, or BatchOf<T> (BatchReader), whose items are T.
template <class T, class Wire = T>
class Reader : public eprosima::fastdds::dds::DataReaderListener, public Endpoint {
 public:
  // Called with the lock held for every sample accepted (a batch's items one by one), in the order they go into
  // pending(), with the writer's source timestamp (ns since the epoch): the recorder's recording of the topic.
  using Tap = std::function<void(const T&, long long)>;
  // With a tap from the first sample on.
  Reader(Participant& p, Tap tap) : Reader(p, Topic<Wire>::profile, std::move(tap)) {}
  // profile: the data_reader profile of deploy/dds/landsim.xml (the topic's own unless given: `echo`'s best effort).
  explicit Reader(Participant& p, const char* profile = Topic<Wire>::profile, Tap tap = {}) : p_(p), tap_(std::move(tap)) {
    eprosima::fastdds::dds::DataReaderQos qos = eprosima::fastdds::dds::DATAREADER_QOS_DEFAULT;
    if (p.subscriber()->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("no data_reader profile '") + profile + "' in " + profile_file());
    reader_ = p.subscriber()->create_datareader(p.template topic<Wire>(), qos, this);
    if (!reader_) throw std::runtime_error(std::string("cannot create a reader of ") + Topic<Wire>::name);
    p_.attach(this);
  }
  ~Reader() override {
    p_.detach(this);
    p_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The samples taken so far (a batch's items one by one); only with the participant's lock held (inside
  // Participant::wait_until).
  std::deque<T>& pending() { return pending_; }
  const char* topic() const override { return Topic<Wire>::name; }
  Direction direction() const override { return Direction::read; }
  int matched() const override { return matched_.load(); }
  int lost() const { return lost_.load(); }
  // Writers whose liveliness lease ran out (a process that stopped without leaving).
  int not_alive() const { return not_alive_.load(); }

  std::vector<ParticipantId> matched_participants() const override { return peers_.ids(); }
  // Samples refused (a writer that is not the owner of a role that writes the topic).
  long refused() const { return refused_.load(); }
  // A tap from now on (with the lock held; a reader whose first samples may come before: the constructor's).
  void tap(Tap t) { tap_ = std::move(t); }

  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    Wire sample;
    eprosima::fastdds::dds::SampleInfo info;
    {
      std::lock_guard<std::mutex> lock(p_.mutex());
      while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        ParticipantId id;
        const auto& prefix = info.sample_identity.writer_guid().guidPrefix;
        std::copy(std::begin(prefix.value), std::end(prefix.value), id.begin());
        const long long stamp = info.source_timestamp.to_ns();
        if constexpr (std::is_same_v<Wire, T>) take(id, sample, stamp);
        else
          for (const T& item : sample.items()) take(id, item, stamp);
      }
    }
    p_.notify(true);
  }
  void release(const ParticipantId&) override {
    std::deque<Kept> kept;
    kept.swap(kept_);
    for (auto& k : kept) take(k.writer, k.sample, k.stamp);
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(p_.mutex());
      peers_.update(s.last_publication_handle, s.current_count_change);
    }
    matched_.store(s.current_count);
    p_.notify();
  }
  void on_sample_lost(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::SampleLostStatus& s) override {
    lost_.store(s.total_count);
    p_.notify();
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    not_alive_.store(s.not_alive_count);
    p_.notify();
  }

 private:
  Participant& p_;
  Tap tap_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  // With the lock held: into pending(), kept until the roster knows the writer, or refused.
  void take(const ParticipantId& writer, const T& sample, long long stamp) {
    switch (p_.roster().writer(writer, Topic<Wire>::name)) {
      case Verdict::accepted:
        if (tap_) tap_(sample, stamp);
        pending_.push_back(sample);
        break;
      case Verdict::unknown: kept_.push_back({writer, sample, stamp}); break;
      case Verdict::refused:
        ++refused_;
        p_.roster().refused(writer, Topic<Wire>::name);
        p_.dispatch();
        break;
    }
  }

  struct Kept {
    ParticipantId writer;
    T sample;
    long long stamp;
  };
  std::deque<T> pending_;
  std::deque<Kept> kept_;  // from participants not discovered yet
  std::atomic<int> matched_{0}, lost_{0}, not_alive_{0};
  std::atomic<long> refused_{0};
  MatchedParticipants peers_;
};

// The lockstep's reader of a per-vehicle type: its batch topic, the items in pending() one by one.
template <class T>
using BatchReader = Reader<T, typename BatchOf<T>::type>;

// The lockstep's writer of a per-vehicle type (issue 14): write() adds the sample to the batch held, and the
// participant sends it when the service waits again (a full one, of kBatchItems, at once) — one sample a turn for
// every vehicle instead of one a vehicle. Each sample also goes at once to the per-vehicle topic while some reader
// (a consumer: a Cyclone program, a ROS 2 node) is matched there; no process of the run reads it.
template <class T>
class BatchWriter : private Participant::Held {
 public:
  explicit BatchWriter(Participant& p) : p_(p), batches_(p), each_(p) { p_.hold(this); }
  ~BatchWriter() override { p_.release_held(this); }
  BatchWriter(const BatchWriter&) = delete;
  BatchWriter& operator=(const BatchWriter&) = delete;

  void write(T& sample) {
    batch_.items().push_back(sample);
    if (each_.matched() > 0) each_.write(sample);
    if (batch_.items().size() == kBatchItems) send();
  }
  // What is held, now (the participant's wait does it).
  void send() override {
    if (batch_.items().empty()) return;
    batches_.write(batch_);
    batch_.items().clear();
  }
  // The run's readers of the batches (the consumers' view not counted).
  int matched() const { return batches_.matched(); }

 private:
  Participant& p_;
  Writer<typename BatchOf<T>::type> batches_;
  Writer<T> each_;
  typename BatchOf<T>::type batch_;  // what is held
};

}  // namespace landsim::dds
