// issue 16, docs/recording.md: the SQLite recording of a run's topics (topic_recording.hpp), rosbag2's sqlite3 layout.
#include "landsim/sim/topic_recording.hpp"

#include <cerrno>
#include <filesystem>

#include "landsim/sim/output_file.hpp"
#include "sqlite_connection.hpp"

namespace landsim::sim {

namespace {

// rosbag2's sqlite3 storage, schema version 3 (ROS 2 Humble), and Iron's message_definitions.
constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
    "INSERT OR IGNORE INTO schema VALUES(3, 'landsim');"
    "CREATE TABLE IF NOT EXISTS metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, "
    "metadata TEXT NOT NULL);"
    "CREATE TABLE IF NOT EXISTS topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
    "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
    "CREATE TABLE IF NOT EXISTS messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
    "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
    "CREATE TABLE IF NOT EXISTS message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL UNIQUE, "
    "encoding TEXT NOT NULL, encoded_message_definition TEXT NOT NULL, type_description_hash TEXT NOT NULL);";

// rosbag2's index of the messages by time: made once at the end (a B-tree insert a message cost the recorder more
// than the message's own); a recording cut short has none, and reads the same.
constexpr const char* kIndex = "CREATE INDEX IF NOT EXISTS timestamp_idx ON messages (timestamp ASC);";

std::string text_column(sqlite3_stmt* s, int j) {
  const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(s, j));
  return t ? std::string(t, static_cast<std::size_t>(sqlite3_column_bytes(s, j))) : std::string();
}

}  // namespace

struct TopicRecordingWriter::Impl {
  Connection db;
  Statement insert;
  long long messages = 0;
  bool open = false;  // a transaction
  explicit Impl(const std::string& file) : db(file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) {}
  void begin() {
    if (!open) db.execute("BEGIN");
    open = true;
  }
};

// A write that fails (a full disk, an I/O error) as every file of the run folder's does: sim::WriteError with the
// system's reason, so that the recorder stops the run naming the file (docs/runtime.md "Behaviour under trouble").
template <class F>
auto TopicRecordingWriter::writing(F f) {
  try {
    return f();
  } catch (const WriteError&) {
    throw;
  } catch (const std::runtime_error&) {
    const int e = !impl_ ? errno
                  : (sqlite3_errcode(impl_->db.handle()) & 0xff) == SQLITE_FULL ? ENOSPC  // a full disk, said so
                                                                             : sqlite3_system_errno(impl_->db.handle());
    throw WriteError(file_, e ? e : EIO);
  }
}

TopicRecordingWriter::TopicRecordingWriter(const std::string& file, long long keep) : file_(file) {
  if (keep < 0) {
    std::error_code ignored;  // a database of an earlier run in this folder (landsim run --force)
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(file + suffix, ignored);
  }
  writing([&] {
    impl_ = std::make_unique<Impl>(file);
    // Write-ahead log, synced at checkpoints only: a commit is cheap, and a process killed keeps every committed
    // message (a crash of the machine may lose the last ones, never the file).
    impl_->db.execute("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    impl_->db.execute(kSchema);
    if (keep >= 0) impl_->db.execute("DELETE FROM messages WHERE id > " + std::to_string(keep));
    Statement count = impl_->db.prepare("SELECT COUNT(*) FROM messages");
    impl_->db.check(sqlite3_step(count.get()));
    impl_->messages = sqlite3_column_int64(count.get(), 0);
    impl_->insert = impl_->db.prepare("INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)");
  });
  if (keep >= 0 && impl_->messages != keep)
    impl_->db.fail("the checkpoint counts " + std::to_string(keep) + " messages, the file has " +
                   std::to_string(impl_->messages));
}

TopicRecordingWriter::~TopicRecordingWriter() {
  if (impl_ && impl_->open) impl_->db.rollback();  // commit() was not reached: an error on the way out
}

long long TopicRecordingWriter::topic(const std::string& name, const std::string& type, const std::string& qos_profile) {
  return writing([&] {
    Statement find = impl_->db.prepare("SELECT id FROM topics WHERE name = ?");
    sqlite3_bind_text(find.get(), 1, name.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(find.get()) == SQLITE_ROW) return static_cast<long long>(sqlite3_column_int64(find.get(), 0));
    Statement add = impl_->db.prepare(
        "INSERT INTO topics(name, type, serialization_format, offered_qos_profiles) VALUES(?, ?, 'cdr', ?)");
    sqlite3_bind_text(add.get(), 1, name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(add.get(), 2, type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(add.get(), 3, qos_profile.c_str(), -1, SQLITE_TRANSIENT);
    impl_->db.check(sqlite3_step(add.get()));
    return static_cast<long long>(sqlite3_last_insert_rowid(impl_->db.handle()));
  });
}

void TopicRecordingWriter::definition(const std::string& type, const std::string& idl) {
  writing([&] {
    Statement add = impl_->db.prepare(
        "INSERT OR IGNORE INTO message_definitions(topic_type, encoding, encoded_message_definition, "
        "type_description_hash) VALUES(?, 'idl', ?, '')");
    sqlite3_bind_text(add.get(), 1, type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(add.get(), 2, idl.c_str(), -1, SQLITE_TRANSIENT);
    impl_->db.check(sqlite3_step(add.get()));
  });
}

void TopicRecordingWriter::add(long long topic_id, long long timestamp, const std::uint8_t* data, std::size_t size) {
  writing([&] {
    impl_->begin();
    sqlite3_stmt* s = impl_->insert.get();
    sqlite3_bind_int64(s, 1, topic_id);
    sqlite3_bind_int64(s, 2, timestamp);
    sqlite3_bind_blob(s, 3, data, static_cast<int>(size), SQLITE_STATIC);
    const int rc = sqlite3_step(s);
    sqlite3_reset(s);
    impl_->db.check(rc);
  });
  ++impl_->messages;
}

void TopicRecordingWriter::finish() {
  commit();
  writing([&] { impl_->db.execute(kIndex); });
}

long long TopicRecordingWriter::commit() {
  if (impl_->open) {
    impl_->open = false;
    writing([&] { impl_->db.execute("COMMIT"); });
  }
  return impl_->messages;
}

const std::string& TopicRecordingWriter::file() const { return file_; }

std::vector<RecordedTopic> recorded_topics(const std::string& file) {
  const Connection db(file, SQLITE_OPEN_READONLY);
  Statement s = db.prepare("SELECT id, name, type, serialization_format, offered_qos_profiles FROM topics ORDER BY id");
  std::vector<RecordedTopic> out;
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW)
    out.push_back({sqlite3_column_int64(s.get(), 0), text_column(s.get(), 1), text_column(s.get(), 2),
                   text_column(s.get(), 3), text_column(s.get(), 4)});
  db.check(rc);
  return out;
}

std::string recorded_definition(const std::string& file, const std::string& type) {
  const Connection db(file, SQLITE_OPEN_READONLY);
  Statement s = db.prepare("SELECT encoded_message_definition FROM message_definitions WHERE topic_type = ?");
  sqlite3_bind_text(s.get(), 1, type.c_str(), -1, SQLITE_TRANSIENT);
  return sqlite3_step(s.get()) == SQLITE_ROW ? text_column(s.get(), 0) : std::string();
}

void for_each_message(const std::string& file, const std::function<void(const RecordedMessage&)>& each,
                      long long topic_id) {
  const Connection db(file, SQLITE_OPEN_READONLY);
  Statement s = db.prepare(topic_id < 0
                               ? "SELECT id, topic_id, timestamp, data FROM messages ORDER BY id"
                               : "SELECT id, topic_id, timestamp, data FROM messages WHERE topic_id = ? ORDER BY id");
  if (topic_id >= 0) sqlite3_bind_int64(s.get(), 1, topic_id);
  RecordedMessage m;
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
    m.id = sqlite3_column_int64(s.get(), 0);
    m.topic_id = sqlite3_column_int64(s.get(), 1);
    m.timestamp = sqlite3_column_int64(s.get(), 2);
    const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.get(), 3));
    m.data.assign(bytes, bytes + sqlite3_column_bytes(s.get(), 3));
    each(m);
  }
  db.check(rc);
}

}  // namespace landsim::sim
