// Every write of a run folder checked (libs/sim output_file.hpp, issue 12): a full disk is an error naming the file,
// never a cut file that passes for a whole one. /dev/full answers every write with ENOSPC, as a full disk does.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landsim/sim/background_csv_writer.hpp"
#include "landsim/sim/csv_writer.hpp"
#include "landsim/sim/output_file.hpp"
#include "sim/temp_files.hpp"

using namespace landsim;

namespace {

// The message of the WriteError that f() throws ("" if none).
template <class F>
std::string write_error(F f) {
  try {
    f();
  } catch (const sim::WriteError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFile, AFullDiskIsAnErrorNamingTheFileAtTheFlush) {
  sim::OutputFile f("/dev/full");
  f.print("%d,%.17g\n", 1, 0.5);  // buffered: nothing written yet
  EXPECT_EQ(write_error([&] { f.flush(); }), "cannot write '/dev/full': No space left on device");
}

TEST(OutputFile, AFullDiskIsAnErrorAtTheCloseToo) {
  sim::OutputFile f("/dev/full");
  f.put("a line\n");
  EXPECT_NE(write_error([&] { f.close(); }).find("No space left on device"), std::string::npos);
}

TEST(OutputFile, AFileThatCannotBeCreatedIsNamed) {
  const std::string path = temp_folder() + "/no/such/folder/vehicle_1.csv";
  EXPECT_EQ(write_error([&] { sim::OutputFile f(path); }), "cannot write '" + path + "': No such file or directory");
}

TEST(CsvWriter, ARowThatDoesNotReachTheDiskIsAnError) {
  // The header is flushed at once: the writer fails on creation; rows fail at their flush.
  EXPECT_NE(write_error([] { sim::CsvWriter w("/dev/full"); }).find("'/dev/full'"), std::string::npos);
}

// Frames of a made-up flight: every field different from row to row.
sim::Sample frame(long k) {
  sim::Sample s;
  s.step = k;
  s.t = 0.01 * static_cast<double>(k);
  for (int i = 0; i < kStateSize; ++i) s.x[i] = std::sin(0.1 * static_cast<double>(k + i)) * 1e3;
  for (int i = 0; i < kControlSize; ++i) s.u[i] = std::cos(0.3 * static_cast<double>(k * i));
  s.air.wind = {1.0 / static_cast<double>(k + 1), -2.5, 1e-9 * static_cast<double>(k)};
  s.airspeed = 70.0 + 1e-3 * static_cast<double>(k);
  return s;
}

std::string text_of(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

TEST(BackgroundCsvWriter, WritesTheRowsOfTheCsvWriterByteForByte) {
  const std::string dir = temp_folder();
  sim::CsvWriter direct(dir + "/direct.csv");
  sim::BackgroundCsvWriter background(dir + "/background.csv");
  for (long k = 0; k < 1001; ++k) {  // batches and a part of one
    direct.write(frame(k));
    background.write(frame(k));
  }
  direct.close();
  background.close();
  const std::string text = text_of(dir + "/background.csv");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1002);
  EXPECT_EQ(text, text_of(dir + "/direct.csv"));
}

TEST(BackgroundCsvWriter, AWriteThatFailsOnItsThreadIsThrownNamingTheFile) {
  // A file limit of 64 KiB (write() then fails with EFBIG, SIGXFSZ ignored): the header passes, a batch does not.
  struct rlimit before {};
  getrlimit(RLIMIT_FSIZE, &before);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = before;
  small.rlim_cur = 64 << 10;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string path = temp_folder() + "/vehicle_1.csv";
  const std::string error = write_error([&] {
    sim::BackgroundCsvWriter w(path);
    for (long k = 0; k < 5000; ++k) w.write(frame(k));
    w.close();
  });
  setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error, "cannot write '" + path + "': File too large");
}

TEST(WriteAtomically, TheFileHoldsTheWholeTextAndNoTemporaryIsLeft) {
  const std::string dir = temp_folder(), path = dir + "/summary.json";
  std::ofstream(path) << "an earlier run's summary";
  sim::write_atomically(path, "{\"new\": true}\n");
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  EXPECT_EQ(text.str(), "{\"new\": true}\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
}

TEST(WriteAtomically, AFailureLeavesWhatWasThereAndNamesTheFile) {
  const std::string dir = temp_folder(), path = dir + "/missing/summary.json";
  EXPECT_NE(write_error([&] { sim::write_atomically(path, "{}"); }).find("summary.json"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
