#pragma once
// landsim-recorder's recording of every topic of the run (issue 16, docs/recording.md): each sample the recorder
// takes — the lockstep's batches item by item, under the per-vehicle topic that is the consumers' view of them —
// serialized as DDS carries it, with its source timestamp, into RUN/recording.db (sim::TopicRecordingWriter,
// rosbag2's sqlite3 layout), beside the CSV files. Serialized under the participant's lock as the samples arrive,
// inserted on the recorder's thread and committed with each flush of the CSV files.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "landsim/dds/cdr.hpp"
#include "landsim/dds/endpoints.hpp"
#include "landsim/sim/topic_recording.hpp"

namespace landsim::services {

class TopicRecorder {
 public:
  static constexpr const char* kFile = "recording.db";
  // keep: the messages a resumed run keeps (its checkpoint's), or -1: a new recording.
  TopicRecorder(const std::string& dir, long long keep) : db_(dir + kFile, keep) {}

  // The tap of a reader of Wire (Reader's constructor, or tap() for one made before its first sample can come): every
  // sample it accepts recorded under the topic of T (for a batch reader: its items').
  template <class T, class Wire = T>
  typename landsim::dds::Reader<T, Wire>::Tap tap() {
    const long long id = topic<T>(landsim::dds::Topic<Wire>::profile);
    return [this, id, serializer = std::make_shared<landsim::dds::Serializer<T>>()](const T& sample, long long stamp) {
      taken_.push_back({id, stamp, taken_bytes_.size(), serializer->append(sample, taken_bytes_)});
    };
  }
  // A sample this process writes (the summary), stamped now. With the participant's lock held.
  template <class T>
  void written(const T& sample) {
    const long long now =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    const std::size_t at = taken_bytes_.size();
    taken_.push_back({topic<T>(landsim::dds::Topic<T>::profile), now, at, landsim::dds::Serializer<T>().append(sample, taken_bytes_)});
  }
  // With the participant's lock held: what the taps have taken, for store().
  bool take() {
    if (taken_.empty()) return false;
    const std::size_t shift = held_bytes_.size();  // taken_'s offsets are into taken_bytes_
    for (Message m : taken_) held_.push_back({m.topic, m.stamp, m.at + shift, m.size});
    held_bytes_.insert(held_bytes_.end(), taken_bytes_.begin(), taken_bytes_.end());
    taken_.clear();
    taken_bytes_.clear();
    return true;
  }
  // The end: what is held stored, the file's index made.
  void finish() {
    store();
    db_.finish();
  }
  // On the recorder's thread: into the file, in the order taken; the number of messages recorded.
  long long store() {
    for (const Message& m : held_) db_.add(m.topic, m.stamp, held_bytes_.data() + m.at, m.size);
    held_.clear();
    held_bytes_.clear();
    return db_.commit();
  }

 private:
  struct Message {  // its payload: `size` bytes at `at` of the buffer beside
    long long topic;
    long long stamp;
    std::size_t at, size;
  };
  template <class T>
  long long topic(const char* profile) {
    typename landsim::dds::Topic<T>::PubSub type;
    const std::string name = type.getName();
    db_.definition(name, idl_defining(name));
    return db_.topic(landsim::dds::Topic<T>::name, name, profile);
  }
  // The IDL file of the project that defines the type ("landsim::msg::VehicleState": struct VehicleState).
  static std::string idl_defining(const std::string& type) {
    const std::string name = type.substr(type.rfind(':') + 1);
    for (const auto& f : std::filesystem::directory_iterator(LANDSIM_IDL_DIR)) {
      if (f.path().extension() != ".idl") continue;
      std::ifstream in(f.path());
      std::stringstream text;
      text << in.rdbuf();
      if (text.str().find("struct " + name + " {") != std::string::npos) return text.str();
    }
    throw std::runtime_error("no IDL file in " LANDSIM_IDL_DIR " defines " + type);
  }

  sim::TopicRecordingWriter db_;
  std::vector<Message> taken_;  // by the taps, under the lock
  std::vector<std::uint8_t> taken_bytes_;
  std::vector<Message> held_;   // taken, not stored yet
  std::vector<std::uint8_t> held_bytes_;
};

}  // namespace landsim::services
