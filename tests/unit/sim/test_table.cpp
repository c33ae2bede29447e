// docs/campaigns.md "Tables and report" (libs/sim table.hpp): a campaign's tables through SQLite and CSV, exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "landsim/sim/output_file.hpp"
#include "landsim/sim/table.hpp"
#include "sim/temp_files.hpp"

using namespace landsim;

namespace {

std::string file_text(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

// What a shell command prints (the sqlite3 CLI).
std::string output_of(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  ::pclose(p);
  return out;
}

std::uint64_t bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

// Equal cell by cell, doubles bit for bit.
void expect_same(const sim::Table& a, const sim::Table& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].size(), b.rows[i].size());
    for (std::size_t j = 0; j < a.rows[i].size(); ++j) {
      ASSERT_EQ(a.rows[i][j].index(), b.rows[i][j].index()) << "row " << i << " column " << a.columns[j];
      if (const auto* d = std::get_if<double>(&a.rows[i][j]))
        EXPECT_EQ(bits(*d), bits(std::get<double>(b.rows[i][j]))) << "row " << i << " column " << a.columns[j];
      else
        EXPECT_EQ(a.rows[i][j], b.rows[i][j]) << "row " << i << " column " << a.columns[j];
    }
  }
}

const double kInf = std::numeric_limits<double>::infinity();

// The awkward values of every kind, in columns named as a campaign names them.
sim::Table awkward_table() {
  sim::Table t{"runs", {"run", "variant", "atmosphere.wind.speed", "say \"when\"", "reason"}, {}};
  const double doubles[] = {-0.0, 0.0, 1e-300, 4.9406564584124654e-324, std::numeric_limits<double>::max(),
                            0.1, -kInf, kInf, 3.0, 2.0 / 3.0};
  const char* texts[] = {"plain", "a, b", "say \"no\"", "two\nlines", "", "µ ± σ", "cr\r\nlf"};
  long long run = std::numeric_limits<long long>::min();
  for (std::size_t i = 0; i < std::size(doubles); ++i) {
    t.rows.push_back({run, std::string(texts[i % std::size(texts)]), doubles[i],
                      i % 3 ? sim::Cell{static_cast<long long>(i)} : sim::Cell{std::monostate{}},
                      i % 2 ? sim::Cell{std::string("diverged")} : sim::Cell{}});
    run = i ? static_cast<long long>(i) * 1000000007LL : std::numeric_limits<long long>::max();
  }
  return t;
}

TEST(Table, SQLiteGivesBackEveryValueBitForBit) {
  const std::string db = temp_folder() + "/campaign.db";
  const sim::Table t = awkward_table();
  sim::write_sqlite(db, {t});
  const auto back = sim::read_sqlite(db);
  ASSERT_EQ(back.size(), 1u);
  expect_same(t, back[0]);
  EXPECT_TRUE(std::signbit(std::get<double>(back[0].rows[0][2])));  // -0.0 kept (no REAL affinity)
}

TEST(Table, NaNIsWrittenAsNull) {
  const std::string dir = temp_folder();
  const sim::Table t{"summary", {"probability"}, {{std::numeric_limits<double>::quiet_NaN()}, {0.5}}};
  sim::write_sqlite(dir + "/c.db", {t});
  const auto back = sim::read_sqlite(dir + "/c.db");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(back.at(0).rows.at(0).at(0)));
  EXPECT_EQ(std::get<double>(back.at(0).rows.at(1).at(0)), 0.5);
  sim::write_csv(dir + "/c.csv", t);
  EXPECT_EQ(file_text(dir + "/c.csv"), "probability\n\n0.5\n");
}

TEST(Table, WritingReplacesATableOfTheSameNameAndKeepsTheOthers) {
  const std::string db = temp_folder() + "/campaign.db";
  const sim::Table limits{"limits", {"criterion", "limit_high"}, {{std::string("sink"), 3.05}}};
  sim::write_sqlite(db, {sim::Table{"runs", {"run", "seed"}, {{0LL, 7LL}, {1LL, 8LL}, {2LL, 9LL}}}, limits});
  const sim::Table runs{"runs", {"run", "status"}, {{5LL, std::string("landed")}}};
  sim::write_sqlite(db, {runs});
  const auto back = sim::read_sqlite(db);
  ASSERT_EQ(back.size(), 2u);
  expect_same(back[0], limits);
  expect_same(back[1], runs);
}

TEST(Table, AFailedWriteChangesNothing) {
  const std::string db = temp_folder() + "/campaign.db";
  const sim::Table runs{"runs", {"run"}, {{1LL}}};
  sim::write_sqlite(db, {runs});
  // The second table is refused by SQLite (a duplicate column) after the first was replaced: all rolled back.
  const sim::Table replaced{"runs", {"run"}, {{2LL}}}, bad{"summary", {"n", "n"}, {{1LL, 2LL}}};
  try {
    sim::write_sqlite(db, {replaced, bad});
    FAIL() << "a duplicate column was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + db + "'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("duplicate column name"), std::string::npos) << e.what();
  }
  const auto back = sim::read_sqlite(db);
  ASSERT_EQ(back.size(), 1u);
  expect_same(back[0], runs);
}

TEST(Table, ARowOfTheWrongWidthIsRefusedNamingTableAndRow) {
  const std::string db = temp_folder() + "/campaign.db";
  try {
    sim::write_sqlite(db, {sim::Table{"runs", {"run", "seed"}, {{0LL, 1LL}, {1LL}}}});
    FAIL() << "a short row was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "SQLite database '" + db + "': table 'runs' row 1 has 1 cells for 2 columns");
  }
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(Table, AnUnwritableDatabaseIsAnErrorNamingTheFile) {
  const std::string dir = temp_folder(), db = dir + "/no/such/folder/campaign.db";
  const sim::Table t{"runs", {"run"}, {{1LL}}};
  try {
    sim::write_sqlite(db, {t});
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "SQLite database '" + db + "': unable to open database file");
  }
  // A file that is no database.
  std::ofstream(dir + "/notes.db") << "these are not the tables you are looking for, nor a database header either\n";
  try {
    sim::write_sqlite(dir + "/notes.db", {t});
    FAIL() << "wrote into a text file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + dir + "/notes.db': file is not a database"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(sim::read_sqlite(dir + "/missing.db"), std::runtime_error);
}

TEST(Table, TheSqliteCommandLineReadsTheDatabase) {
  ASSERT_EQ(std::system("command -v sqlite3 >/dev/null"), 0) << "sqlite3 not on PATH (deploy/install-deps)";
  const std::string db = temp_folder() + "/campaign.db";
  sim::write_sqlite(db, {awkward_table()});
  EXPECT_EQ(output_of("sqlite3 " + db + " 'SELECT \"atmosphere.wind.speed\", typeof(\"atmosphere.wind.speed\"), "
                                        "typeof(run), typeof(\"say \"\"when\"\"\") FROM runs WHERE rowid = 3'"),
            "1.0e-300|real|integer|integer\n");
  EXPECT_EQ(output_of("sqlite3 " + db + " 'SELECT count(*), sum(reason IS NULL) FROM runs'"), "10|5\n");
  const std::string schema = output_of("sqlite3 " + db + " .schema");
  EXPECT_NE(schema.find("\"run\" INTEGER, \"variant\" TEXT, \"atmosphere.wind.speed\", \"say \"\"when\"\"\" INTEGER, "
                        "\"reason\" TEXT"),
            std::string::npos)
      << schema;
}

TEST(Table, CsvQuotesTextThatNeedsItAndGivesNumbersBackExactly) {
  const std::string path = temp_folder() + "/summary.csv";
  const sim::Table t{"summary",
                     {"variant", "a,b", "probability", "n"},
                     {{std::string("say \"no\", twice"), std::string("two\nlines"), 0.1, 200LL},
                      {std::string("plain"), sim::Cell{}, -0.0, -3LL},
                      {std::string(""), std::string("x"), 1e-300, sim::Cell{}}}};
  sim::write_csv(path, t);
  EXPECT_EQ(file_text(path),
            "variant,\"a,b\",probability,n\n"
            "\"say \"\"no\"\", twice\",\"two\nlines\",0.10000000000000001,200\n"
            "plain,,-0,-3\n"
            ",x,1e-300,\n");
  EXPECT_EQ(bits(std::strtod("0.10000000000000001", nullptr)), bits(0.1));
  EXPECT_EQ(bits(std::strtod("-0", nullptr)), bits(-0.0));
}

TEST(Table, AnUnwritableCsvIsAWriteErrorNamingTheFile) {
  const std::string path = temp_folder() + "/missing/campaign.csv";
  try {
    sim::write_csv(path, sim::Table{"runs", {"run"}, {{1LL}}});
    FAIL() << "wrote into a missing folder";
  } catch (const sim::WriteError& e) {
    EXPECT_EQ(e.file(), path);
  }
  EXPECT_THROW(sim::write_csv("/dev/full", sim::Table{"runs", {"run"}, {{1LL}}}), sim::WriteError);
}

}  // namespace

// RFC 4180 for the CSV files written beside the tables (the takeover study's points and variants hold commas:
// "glideslope capture, §11 regulator", "anthropocentric, takeover").
TEST(Table, ACsvFieldIsQuotedWhereItMustBe) {
  EXPECT_EQ(landsim::sim::csv_field("glideslope 150 m"), "glideslope 150 m");
  EXPECT_EQ(landsim::sim::csv_field("glideslope capture, §11 regulator"), "\"glideslope capture, §11 regulator\"");
  EXPECT_EQ(landsim::sim::csv_field("a \"quoted\" name"), "\"a \"\"quoted\"\" name\"");
  EXPECT_EQ(landsim::sim::csv_field("two\nlines"), "\"two\nlines\"");
}
