// docs/campaigns.md "Tables and report": the SQLite and CSV writers of sim::Table (table.hpp).
#include "landsim/sim/table.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "landsim/sim/output_file.hpp"
#include "sqlite_connection.hpp"

namespace landsim::sim {

namespace {

// "…", the quotes inside doubled: an SQL identifier (column names hold dots: atmosphere.wind.speed) or a CSV field.
std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string csv_field(const std::string& text) {
  return text.find_first_of(",\"\r\n") == std::string::npos ? text : quoted(text);
}

namespace {

// The declared type of column j (table.hpp: INTEGER, TEXT, or none so that a double keeps -0.0).
std::string declared_type(const Table& t, std::size_t j) {
  bool integers = false, texts = false, others = false;
  for (const auto& row : t.rows) {
    if (std::holds_alternative<long long>(row[j])) integers = true;
    else if (std::holds_alternative<std::string>(row[j])) texts = true;
    else if (std::holds_alternative<double>(row[j])) others = true;
  }
  if (integers && !texts && !others) return " INTEGER";
  if (texts && !integers && !others) return " TEXT";
  return "";
}

// Every row as wide as the header; `what` names the file ("SQLite database 'DIR/campaign.db'").
void check_shape(const std::string& what, const Table& t) {
  if (t.columns.empty()) throw std::runtime_error(what + ": table '" + t.name + "' has no columns");
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i].size() != t.columns.size())
      throw std::runtime_error(what + ": table '" + t.name + "' row " + std::to_string(i) +
                               " has " + std::to_string(t.rows[i].size()) + " cells for " +
                               std::to_string(t.columns.size()) + " columns");
}

void bind(const Connection& c, sqlite3_stmt* s, int index, const Cell& cell) {
  int rc = SQLITE_OK;
  if (const auto* i = std::get_if<long long>(&cell)) rc = sqlite3_bind_int64(s, index, *i);
  else if (const auto* d = std::get_if<double>(&cell))
    rc = std::isnan(*d) ? sqlite3_bind_null(s, index) : sqlite3_bind_double(s, index, *d);
  else if (const auto* text = std::get_if<std::string>(&cell))
    rc = sqlite3_bind_text(s, index, text->data(), static_cast<int>(text->size()), SQLITE_TRANSIENT);
  else rc = sqlite3_bind_null(s, index);
  c.check(rc);
}

void replace_table(const Connection& c, const Table& t) {
  std::string create = "CREATE TABLE " + quoted(t.name) + " (", insert = "INSERT INTO " + quoted(t.name) + " VALUES (";
  for (std::size_t j = 0; j < t.columns.size(); ++j) {
    create += (j ? ", " : "") + quoted(t.columns[j]) + declared_type(t, j);
    insert += j ? ", ?" : "?";
  }
  c.execute("DROP TABLE IF EXISTS " + quoted(t.name));
  c.execute(create + ")");
  const Statement s = c.prepare(insert + ")");
  for (const auto& row : t.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) bind(c, s.get(), static_cast<int>(j + 1), row[j]);
    c.check(sqlite3_step(s.get()));
    c.check(sqlite3_reset(s.get()));
  }
}

Cell column_cell(sqlite3_stmt* s, int j) {
  switch (sqlite3_column_type(s, j)) {
    case SQLITE_INTEGER: return static_cast<long long>(sqlite3_column_int64(s, j));
    case SQLITE_FLOAT: return sqlite3_column_double(s, j);
    case SQLITE_NULL: return std::monostate{};
    default: {
      const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(s, j));
      return std::string(text, static_cast<std::size_t>(sqlite3_column_bytes(s, j)));
    }
  }
}

Table read_table(const Connection& c, const std::string& name) {
  Table t{name, {}, {}};
  const Statement s = c.prepare("SELECT * FROM " + quoted(name) + " ORDER BY rowid");
  const int n = sqlite3_column_count(s.get());
  for (int j = 0; j < n; ++j) t.columns.emplace_back(sqlite3_column_name(s.get(), j));
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
    auto& row = t.rows.emplace_back();
    for (int j = 0; j < n; ++j) row.push_back(column_cell(s.get(), j));
  }
  c.check(rc);
  return t;
}

void put_cell(OutputFile& f, const Cell& cell) {
  if (const auto* i = std::get_if<long long>(&cell)) f.print("%lld", *i);
  else if (const auto* d = std::get_if<double>(&cell)) {
    if (!std::isnan(*d)) f.print("%.17g", *d);
  } else if (const auto* text = std::get_if<std::string>(&cell)) f.put(csv_field(*text));
}

}  // namespace

void write_sqlite(const std::string& db_file, const std::vector<Table>& tables) {
  for (const auto& t : tables) check_shape("SQLite database '" + db_file + "'", t);
  const Connection c(db_file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  c.execute("BEGIN IMMEDIATE");
  try {
    for (const auto& t : tables) replace_table(c, t);
    c.execute("COMMIT");
  } catch (...) {
    c.rollback();
    throw;
  }
}

std::vector<Table> read_sqlite(const std::string& db_file) {
  const Connection c(db_file, SQLITE_OPEN_READONLY);
  std::vector<std::string> names;
  {
    const Statement s = c.prepare("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite\\_%' "
                                  "ESCAPE '\\' ORDER BY rowid");
    int rc;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW)
      names.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 0)));
    c.check(rc);
  }
  std::vector<Table> tables;
  for (const auto& name : names) tables.push_back(read_table(c, name));
  return tables;
}

void write_csv(const std::string& file, const Table& t) {
  check_shape("CSV file '" + file + "'", t);
  OutputFile f(file);
  for (std::size_t j = 0; j < t.columns.size(); ++j) {
    if (j) f.put(',');
    f.put(csv_field(t.columns[j]));
  }
  f.put('\n');
  for (const auto& row : t.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j) f.put(',');
      put_cell(f, row[j]);
    }
    f.put('\n');
  }
  f.close();
}

}  // namespace landsim::sim
