#pragma once
// Typed writers and readers of the run's topics, with the QoS of their profile in deploy/dds/landsim.xml.
// A reader takes every arriving sample into a queue guarded by the participant's lock and wakes the
// participant's waiters; a service moves the samples out inside its wait predicate (which holds the lock).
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
#include <stdexcept>
#include <string>

#include "landsim/dds/participant.hpp"

namespace landsim::dds {

template <class T>
class Writer : public eprosima::fastdds::dds::DataWriterListener, public Endpoint {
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
    p_.detach(this);
    p_.publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // A full history of unacknowledged samples (a reader that lags, e.g. the recorder) blocks the write for the
  // profile's max_blocking_time; the writer then tries again — backpressure, not an error — for a minute.
  void write(T& sample) {
    for (int attempt = 0; attempt < 12; ++attempt) {
      if (writer_->write(&sample)) return;
      if (stop_requested()) break;
    }
    throw std::runtime_error(std::string("write to ") + Topic<T>::name + " failed (no reader took the samples)");
  }
  // Waits until every matched reader has acknowledged what was written (a stop grant before the process leaves).
  bool acknowledged(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t wait(std::chrono::duration<double>(timeout).count());
    return writer_->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK;
  }
  const char* topic() const override { return Topic<T>::name; }
  Direction direction() const override { return Direction::write; }
  int matched() const override { return matched_.load(); }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    matched_.store(s.current_count);
    p_.notify();
  }

 private:
  Participant& p_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
};

template <class T>
class Reader : public eprosima::fastdds::dds::DataReaderListener, public Endpoint {
 public:
  explicit Reader(Participant& p) : p_(p) {
    eprosima::fastdds::dds::DataReaderQos qos = eprosima::fastdds::dds::DATAREADER_QOS_DEFAULT;
    if (p.subscriber()->get_datareader_qos_from_profile(Topic<T>::profile, qos) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("no data_reader profile '") + Topic<T>::profile + "' in " + profile_file());
    reader_ = p.subscriber()->create_datareader(p.template topic<T>(), qos, this);
    if (!reader_) throw std::runtime_error(std::string("cannot create a reader of ") + Topic<T>::name);
    p_.attach(this);
  }
  ~Reader() override {
    p_.detach(this);
    p_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The samples taken so far; only with the participant's lock held (inside Participant::wait_until).
  std::deque<T>& pending() { return pending_; }
  const char* topic() const override { return Topic<T>::name; }
  Direction direction() const override { return Direction::read; }
  int matched() const override { return matched_.load(); }
  int lost() const { return lost_.load(); }
  // Writers whose liveliness lease ran out (a process that stopped without leaving).
  int not_alive() const { return not_alive_.load(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    {
      std::lock_guard<std::mutex> lock(p_.mutex());
      while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) pending_.push_back(sample);
    }
    p_.notify();
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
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
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::deque<T> pending_;
  std::atomic<int> matched_{0}, lost_{0}, not_alive_{0};
};

}  // namespace landsim::dds
