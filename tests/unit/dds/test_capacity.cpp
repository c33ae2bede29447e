// Issue 37, docs/runtime.md "What a run can hold": the limits of a DDS profile that a run of N vehicles exceeds, each
// named with its file, line, profile and field, read from the XML before any process starts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "landsim/dds/capacity.hpp"

namespace {

std::string project_profile() { return std::string(LANDSIM_SOURCE_DIR) + "/deploy/dds/landsim.xml"; }

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The project's profile with `from` replaced by `to` (each once), in a file of its own.
std::string edited_profile(const std::string& tag, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string xml = text_of(project_profile());
  for (const auto& [from, to] : edits) {
    const auto at = xml.find(from);
    if (at == std::string::npos) throw std::runtime_error("the profile has no '" + from + "'");
    xml.replace(at, from.size(), to);
  }
  const auto file = std::filesystem::temp_directory_path() / ("landsim-capacity-" + tag + "-" + std::to_string(getpid()) + ".xml");
  std::ofstream(file) << xml;
  return file.string();
}

int line_of(const std::string& path, const std::string& what, std::size_t from = 0) {
  const std::string xml = text_of(path);
  const auto at = xml.find(what, from);
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'));
}

TEST(Capacity, TheProjectsProfileCarriesAWorldOf1024Vehicles) {
  for (std::size_t n : {1u, 11u, 65u, 256u, 1024u})
    EXPECT_TRUE(landsim::dds::capacity_shortfalls(project_profile(), {n, 0}).empty()) << n << " vehicles";
  // Over hosts: the logs of 28 hosts of every service.
  EXPECT_TRUE(landsim::dds::capacity_shortfalls(project_profile(), {4, 28 * 9}).empty());
}

TEST(Capacity, AWorldBeyondTheProfilesBoundIsRefusedNamingEveryLimit) {
  const auto why = landsim::dds::capacity_shortfalls(project_profile(), {1025, 0});
  ASSERT_FALSE(why.empty());
  const std::string all = [&] {
    std::string a;
    for (const auto& w : why) a += w + "\n";
    return a;
  }();
  // The step topics' 1024 instances, writers and readers; the run's events need one more than its vehicles.
  EXPECT_NE(all.find("data_writer profile 'step': max_instances 1024, the run needs 1025"), std::string::npos) << all;
  EXPECT_NE(all.find("data_reader profile 'step': max_instances 1024, the run needs 1025"), std::string::npos) << all;
  EXPECT_NE(all.find("data_writer profile 'config': max_instances 1025, the run needs 1026 (landsim/event: its 1025 "
                     "vehicles and the run's own)"),
            std::string::npos)
      << all;
}

// Fast DDS's default of 10 instances (the profile of issue 37's stall): named as the default, at the profile's line.
TEST(Capacity, ADefaultLimitOfTenInstancesIsNamedAsFastDdssDefault) {
  const std::string limits =
      "<resourceLimitsQos><max_samples>102500</max_samples><max_instances>1025</max_instances>"
      "<max_samples_per_instance>100</max_samples_per_instance></resourceLimitsQos>";
  const std::string file = edited_profile("default", {{limits, ""}, {limits, ""}});
  const auto why = landsim::dds::capacity_shortfalls(file, {12, 0});
  std::filesystem::remove(file);
  ASSERT_EQ(why.size(), 2u);  // config's writer and reader (their 5000 samples hold 13 instances of 100)
  EXPECT_EQ(why[0], file + ":" + std::to_string(line_of(project_profile(), "<data_writer profile_name=\"config\">")) +
                        ": data_writer profile 'config': max_instances 10 (Fast DDS's default), the run needs 13 "
                        "(landsim/event: its 12 vehicles and the run's own)");
  EXPECT_EQ(why[1].find(file + ":" + std::to_string(line_of(project_profile(), "<data_reader profile_name=\"config\">")) +
                        ": data_reader profile 'config': max_instances 10 (Fast DDS's default)"),
            0u)
      << why[1];
}

// A limit given in the file is named at its own line.
TEST(Capacity, AGivenLimitIsNamedAtItsLine) {
  const std::string file = edited_profile("given", {{"<max_instances>1024</max_instances>", "<max_instances>8</max_instances>"}});
  const auto why = landsim::dds::capacity_shortfalls(file, {16, 0});
  ASSERT_EQ(why.size(), 1u);  // the step writer's; its reader keeps 1024
  EXPECT_EQ(why[0], file + ":" + std::to_string(line_of(file, "<max_instances>8</max_instances>")) +
                        ": data_writer profile 'step': max_instances 8, the run needs 16 (landsim/vehicle_state: its 16 vehicles)");
  std::filesystem::remove(file);
}

TEST(Capacity, AFileThatIsNoProfileIsRefusedNamingIt) {
  EXPECT_THROW(landsim::dds::capacity_shortfalls("/nonexistent/landsim.xml", {1, 0}), std::runtime_error);
  const std::string file = edited_profile("no-step", {{"<data_writer profile_name=\"step\">", "<data_writer profile_name=\"steps\">"}});
  try {
    landsim::dds::capacity_shortfalls(file, {1, 0});
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file + ": no data_writer profile 'step'");
  }
  std::filesystem::remove(file);
}

}  // namespace
