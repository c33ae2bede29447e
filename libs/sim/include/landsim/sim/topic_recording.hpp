#pragma once
// The recording of every topic of a run (issue 16, docs/recording.md): each sample's serialized payload (CDR, as it
// went on the wire: the 4-byte encapsulation header first) and its source timestamp, in an SQLite database in the
// run folder, laid out as rosbag2's sqlite3 storage (ROS 2 Humble, schema version 3): a `topics` table (id, name,
// type, serialization_format, offered_qos_profiles) and a `messages` table (id, topic_id, timestamp in ns since the
// epoch, data), with `message_definitions` (the topics' IDL, as rosbag2 stores a type's definition since Iron).
// Plain bytes and names: no DDS here (libs/dds serializes, services/recorder writes, `landsim replay` reads).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace landsim::sim {

struct RecordedTopic {
  long long id = 0;
  std::string name;                  // the DDS topic, "landsim/vehicle_state"
  std::string type;                  // the IDL type, "landsim::msg::VehicleState"
  std::string serialization_format;  // "cdr"
  std::string offered_qos_profiles;  // the writer's profile in deploy/dds/landsim.xml, "step"
};

struct RecordedMessage {
  long long id = 0;  // the order recorded in
  long long topic_id = 0;
  long long timestamp = 0;  // ns since the epoch: the writer's source timestamp
  std::vector<std::uint8_t> data;
};

class TopicRecordingWriter {
 public:
  // Creates the database `file` (an earlier one is replaced) or, with keep >= 0, goes on after its first `keep`
  // messages (a resumed run: the rows recorded after the checkpoint are removed). A write that fails throws
  // sim::WriteError naming the file and the system's reason (output_file.hpp), as every file of a run folder.
  explicit TopicRecordingWriter(const std::string& file, long long keep = -1);
  ~TopicRecordingWriter();
  TopicRecordingWriter(const TopicRecordingWriter&) = delete;
  TopicRecordingWriter& operator=(const TopicRecordingWriter&) = delete;

  // The topic's id (the one recorded before under that name, if any).
  long long topic(const std::string& name, const std::string& type, const std::string& qos_profile);
  // The IDL that defines `type` (stored once a type).
  void definition(const std::string& type, const std::string& idl);
  // A message, in the open transaction (commit() puts it in the file).
  void add(long long topic_id, long long timestamp, const std::uint8_t* data, std::size_t size);
  // Everything added is in the file (one transaction); the number of messages recorded so far.
  long long commit();
  // The end of the recording: committed, and rosbag2's index of the messages by time made.
  void finish();
  const std::string& file() const;

 private:
  template <class F>
  auto writing(F f);
  struct Impl;
  std::string file_;
  std::unique_ptr<Impl> impl_;
};

// Reading a recording back (replay, tests): the topics, and the messages in the order recorded (optionally those
// of one topic only), each passed to `each`.
std::vector<RecordedTopic> recorded_topics(const std::string& file);
std::string recorded_definition(const std::string& file, const std::string& type);  // "" if none
void for_each_message(const std::string& file, const std::function<void(const RecordedMessage&)>& each,
                      long long topic_id = -1);

}  // namespace landsim::sim
