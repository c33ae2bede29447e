#pragma once
// A topic's sample as a JSON object (`landsim echo`, docs/topic-contract.md "Watching a run"): for the topics the
// recorder keeps as CSV, the keys are its columns' names and the values the same numbers (the x and u arrays by
// their docs/specification.md §1 names), so that a line of `landsim echo` and a row of the recorder's file are one and
// the same.
#include <nlohmann/json.hpp>

#include "landsim/dds/topics.hpp"

namespace landsim::orchestrator {

using TopicJson = nlohmann::ordered_json;

TopicJson to_json(const msg::VehicleState& m);
TopicJson to_json(const msg::AirData& m);
TopicJson to_json(const msg::Controls& m);
TopicJson to_json(const msg::VehicleEnd& m);
TopicJson to_json(const msg::VehicleStep& m);  // an item of the plant's Progress
TopicJson to_json(const msg::ShipState& m);
TopicJson to_json(const msg::Event& m);
TopicJson to_json(const msg::StepGrant& m);
TopicJson to_json(const msg::RunConfig& m);
TopicJson to_json(const msg::Summary& m);
TopicJson to_json(const msg::ServiceLog& m);

}  // namespace landsim::orchestrator
