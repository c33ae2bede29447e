#pragma once
// landsim-recorder's recording of every topic of the run (issue 16, docs/recording.md): each sample the recorder
// takes — the lockstep's batches item by item, under the per-vehicle topic that is the consumers' view of them —
// serialized as DDS carries it, with its source timestamp, into RUN/recording.db (sim::TopicRecordingWriter,
// rosbag2's sqlite3 layout), beside the CSV files. Serialized under the participant's lock as the samples arrive,
// inserted on the recorder's thread and committed with each flush of the CSV files.
#include <chrono>
#include <filesystem>
#include <fstream>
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
    return [this, id](const T& sample, long long stamp) { taken_.push_back({id, stamp, landsim::dds::serialized(sample)}); };
  }
  // A sample this process writes (the summary), stamped now. With the participant's lock held.
  template <class T>
  void written(const T& sample) {
    const long long now =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    taken_.push_back({topic<T>(landsim::dds::Topic<T>::profile), now, landsim::dds::serialized(sample)});
  }
  // With the participant's lock held: what the taps have taken, for store().
  bool take() {
    if (taken_.empty()) return false;
    held_.insert(held_.end(), std::make_move_iterator(taken_.begin()), std::make_move_iterator(taken_.end()));
    taken_.clear();
    return true;
  }
  // On the recorder's thread: into the file, in the order taken; the number of messages recorded.
  long long store() {
    for (const Message& m : held_) db_.add(m.topic, m.stamp, m.data.data(), m.data.size());
    held_.clear();
    return db_.commit();
  }

 private:
  struct Message {
    long long topic;
    long long stamp;
    std::vector<std::uint8_t> data;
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
  std::vector<Message> held_;   // taken, not stored yet
};

}  // namespace landsim::services
