#pragma once
// A generic table of results (docs/campaigns.md "Tables and report", issue 13): the campaign's `runs`, `summary`,
// `limits`, `campaign` and `columns` tables, written to an SQLite database (readable by the sqlite3 CLI and pandas) and as CSV.
//
// Round trip: every long long, every double (-0.0, subnormals, ±inf included) and every text reads back exactly
// (read_sqlite; the CSV's %.17g too). NaN is no SQL value: SQLite stores it as NULL, so a NaN cell is written as NULL
// (empty in CSV) and reads back as NULL, which pandas reads as NaN again.
// Declared column types: INTEGER for a column of integers, TEXT for a column of text, none otherwise (doubles,
// mixed or all-NULL columns): SQLite's REAL affinity stores an integral double as an integer and so turns -0.0
// into 0; without a declared type each value keeps its own storage class (typeof() is 'real' for a double).
#include <string>
#include <variant>
#include <vector>

namespace landsim::sim {

using Cell = std::variant<std::monostate, long long, double, std::string>;  // NULL, INTEGER, REAL, TEXT
struct Table {
  std::string name;                         // the SQLite table's name
  std::vector<std::string> columns;         // in order
  std::vector<std::vector<Cell>> rows;      // each of columns.size() cells
};
// Replaces the tables of the same names in the database file (created if missing), in one transaction;
// a failure throws std::runtime_error naming the file and SQLite's message.
void write_sqlite(const std::string& db_file, const std::vector<Table>& tables);
std::vector<Table> read_sqlite(const std::string& db_file);   // every table, rows in rowid order (for tests)
// CSV: header, %.17g numbers, empty for NULL, quoted text where needed (RFC 4180); written through sim::OutputFile.
void write_csv(const std::string& file, const Table& t);
// RFC 4180: a field holding a comma, a quote or a line break quoted, its quotes doubled; any other as it is.
std::string csv_field(const std::string& text);

}  // namespace landsim::sim
