#include "landsim/dds/capacity.hpp"

#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLParser.h>
#include <fastrtps/xmlparser/XMLTree.h>
#include <tinyxml2.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "landsim/dds/topics.hpp"

namespace landsim::dds {
namespace {
namespace xml = eprosima::fastrtps::xmlparser;

// What a profile's writers or readers must hold: the most keys of the run's keyed topics that take it.
struct Need {
  std::size_t keys = 0;
  std::string topic;  // the topic with the most keys
  std::string which;  // what its keys are, for the message
};

template <class T>
void needs(std::map<std::string, Need>& out, std::size_t keys, const std::string& which) {
  Need& n = out[Topic<T>::profile];
  if (keys > n.keys) n = {keys, Topic<T>::name, which};
}

// By profile name, what the run's keyed topics need of it; `landsim echo`'s reader ("echo") reads any of them.
std::map<std::string, Need> profile_needs(const RunSize& run) {
  const std::string vehicles = "its " + std::to_string(run.vehicles) + " vehicles";
  std::map<std::string, Need> out;
  needs<msg::VehicleState>(out, run.vehicles, vehicles);
  needs<msg::Controls>(out, run.vehicles, vehicles);
  needs<msg::AirData>(out, run.vehicles, vehicles);
  needs<msg::VehicleEnd>(out, run.vehicles, vehicles);
  needs<msg::Summary>(out, run.vehicles, vehicles);
  needs<msg::Event>(out, run.vehicles + 1, vehicles + " and the run's own");
  if (run.log_streams > 0) needs<msg::ServiceLog>(out, run.log_streams, std::to_string(run.log_streams) + " host logs");
  out["echo"] = {run.vehicles + 1, std::string(Topic<msg::Event>::name) + " read by landsim echo",
                 vehicles + " and the run's own"};
  return out;
}

// Where a field of <kind profile_name="profile"> is in the file's text: its line, or the element's when the field is
// not given there (then Fast DDS's default holds); line 0 when the profile is not in the file.
struct Place {
  int line = 0;
  bool given = false;
};
Place place_of(const std::string& text, const std::string& kind, const std::string& profile, const std::string& field) {
  const auto open = text.find("<" + kind + " profile_name=\"" + profile + "\"");
  if (open == std::string::npos) return {};
  const auto close = text.find("</" + kind + ">", open);
  auto at = text.find("<" + field + ">", open);
  const bool given = at != std::string::npos && at < close;
  if (!given) at = open;
  return {1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')), given};
}

// The shortfalls of one writer's or reader's topic attributes.
void check(const eprosima::fastrtps::TopicAttributes& topic, const std::string& kind, const std::string& profile,
           const Need& need, const std::string& file, const std::string& text, std::vector<std::string>& out) {
  const auto& limits = topic.resourceLimitsQos;
  const auto keys = static_cast<long>(need.keys);
  const auto shortfall = [&](const std::string& field, long value, long needed, const std::string& why) {
    const Place at = place_of(text, kind, profile, field);
    out.push_back(file + ":" + std::to_string(at.line) + ": " + kind + " profile '" + profile + "': " + field + " " +
                  std::to_string(value) + (at.given ? "" : " (Fast DDS's default)") + ", the run needs " +
                  std::to_string(needed) + " (" + need.topic + ": " + why + ")");
  };
  if (limits.max_instances > 0 && limits.max_instances < keys)
    shortfall("max_instances", limits.max_instances, keys, need.which);
  // Each instance keeps its depth (keep-last) or up to max_samples_per_instance (keep-all) within max_samples.
  const bool keep_last = topic.historyQos.kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS;
  const long each = keep_last ? topic.historyQos.depth : std::max(1, limits.max_samples_per_instance);
  if (limits.max_samples > 0 && limits.max_samples < keys * each)
    shortfall("max_samples", limits.max_samples, keys * each, std::to_string(each) + " samples for each of " + need.which);
}

// The data_writer (PublisherAttributes) or data_reader (SubscriberAttributes) profiles of a parsed file, by name.
template <class Attributes>
std::map<std::string, Attributes> profiles_of(xml::BaseNode& root, xml::NodeType a, xml::NodeType b) {
  std::map<std::string, Attributes> out;
  for (auto& profiles : root.getChildren()) {
    if (profiles->getType() != xml::NodeType::PROFILES) continue;
    for (auto& node : profiles->getChildren()) {
      if (node->getType() != a && node->getType() != b) continue;
      auto* data = static_cast<xml::DataNode<Attributes>*>(node.get());
      const auto name = data->getAttributes().find("profile_name");
      if (name != data->getAttributes().end() && data->get()) out[name->second] = *data->get();
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> capacity_shortfalls(const std::string& file, const RunSize& run) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the DDS profile '" + file + "'");
  std::stringstream text;
  text << in.rdbuf();
  // Only the writer and reader profiles, parsed by Fast DDS's own parser but not into its profile manager: parsing
  // the transports would register them, and the participant that loads the file after would refuse them as
  // duplicates (and the participant profiles need the transports).
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("cannot load the DDS profile '" + file + "': " + doc.ErrorStr());
  tinyxml2::XMLElement* top = doc.RootElement();
  tinyxml2::XMLElement* profiles = top && std::string(top->Name()) == "dds" ? top->FirstChildElement("profiles") : top;
  if (!profiles || std::string(profiles->Name()) != "profiles")
    throw std::runtime_error("cannot load the DDS profile '" + file + "': no <profiles>");
  for (tinyxml2::XMLElement* e = profiles->FirstChildElement(); e;) {
    tinyxml2::XMLElement* next = e->NextSiblingElement();
    const std::string name = e->Name();
    if (name != "data_writer" && name != "data_reader" && name != "publisher" && name != "subscriber") profiles->DeleteChild(e);
    e = next;
  }
  xml::up_base_node_t root;
  if (xml::XMLParser::loadXML(doc, root) != xml::XMLP_ret::XML_OK || !root)
    throw std::runtime_error("cannot load the DDS profile '" + file + "'");
  const auto writers = profiles_of<eprosima::fastrtps::PublisherAttributes>(*root, xml::NodeType::PUBLISHER, xml::NodeType::DATA_WRITER);
  const auto readers = profiles_of<eprosima::fastrtps::SubscriberAttributes>(*root, xml::NodeType::SUBSCRIBER, xml::NodeType::DATA_READER);
  std::vector<std::string> out;
  for (const auto& [profile, need] : profile_needs(run)) {
    const auto writer = writers.find(profile);
    if (writer == writers.end() && profile != "echo") throw std::runtime_error(file + ": no data_writer profile '" + profile + "'");
    if (writer != writers.end()) check(writer->second.topic, "data_writer", profile, need, file, text.str(), out);
    const auto reader = readers.find(profile);
    if (reader == readers.end()) throw std::runtime_error(file + ": no data_reader profile '" + profile + "'");
    check(reader->second.topic, "data_reader", profile, need, file, text.str(), out);
  }
  return out;
}

}  // namespace landsim::dds
