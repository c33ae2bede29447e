#pragma once
// Internal: one open SQLite database file (Debian libsqlite3-dev), shared by the campaign's tables (table.cpp) and
// the recording of a run's topics (topic_recording.cpp); every failure a runtime_error naming the file.
#include <sqlite3.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace landsim::sim {

struct CloseDatabase {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct FinalizeStatement {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Database = std::unique_ptr<sqlite3, CloseDatabase>;
using Statement = std::unique_ptr<sqlite3_stmt, FinalizeStatement>;

// One open database file; every failure a runtime_error naming the file and SQLite's message.
class Connection {
 public:
  Connection(const std::string& file, int flags) : file_(file) {
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(file.c_str(), &db, flags, nullptr);
    db_.reset(db);
    if (rc != SQLITE_OK) fail(db ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
    sqlite3_busy_timeout(db, 10000);
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw std::runtime_error("SQLite database '" + file_ + "': " + message);
  }
  void check(int rc) const {
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) fail(sqlite3_errmsg(db_.get()));
  }
  void execute(const std::string& sql) const { check(sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, nullptr)); }
  void rollback() const noexcept { sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr); }
  Statement prepare(const std::string& sql) const {
    sqlite3_stmt* s = nullptr;
    check(sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &s, nullptr));
    return Statement(s);
  }
  const std::string& file() const { return file_; }
  sqlite3* handle() const { return db_.get(); }

 private:
  std::string file_;
  Database db_;
};

}  // namespace landsim::sim
