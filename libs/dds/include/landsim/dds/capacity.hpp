#pragma once
// What a run's DDS profiles can carry (issue 37, docs/runtime.md "What a run can hold"). A keyed topic holds one
// instance a key — a vehicle on the per-vehicle topics, the run's own events as vehicle 0, a host's service on the
// logs — and a writer or reader whose profile limits its instances below the run's refuses the samples of the
// others: with Fast DDS's default of 10 instances, every distributed run of more than ten vehicles stalled at its end
// (landsim/vehicle_end) or its start (landsim/event). `landsim run` asks before anything starts.
#include <cstddef>
#include <string>
#include <vector>

namespace landsim::dds {

// The keys a run writes on its keyed topics.
struct RunSize {
  std::size_t vehicles = 0;     // the scenario's
  std::size_t log_streams = 0;  // a run over hosts: each host's services and its own "" (ServiceLog's keys)
};

// Every limit of the profile file's data_writer and data_reader profiles that a run of this size exceeds, each a
// sentence naming the file, the line, the profile, the field, its value and what the run needs; empty when the run
// fits. Throws std::runtime_error when the file cannot be read as a Fast DDS profile.
std::vector<std::string> capacity_shortfalls(const std::string& profile_file, const RunSize& run);

}  // namespace landsim::dds
