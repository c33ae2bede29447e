// A plain Fast DDS participant with one reader of landsim/vehicle_state that lists the topics it discovers writers
// of (issue 15, docs/deployment.md "External consumers"): what an external consumer of a run over hosts sees. A
// discovery server tells a client only of the endpoints on its own topics (Fast DDS's Discovery Server v2), hence the
// reader. It takes the profile of LANDSIM_DDS_PROFILE when set (its participant profile "landsim"), else Fast DDS's
// defaults (multicast discovery on every interface of its host). Usage: landsim-topic-probe DOMAIN SECONDS — prints
// each topic name once, as discovered.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "vehiclePubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace {

class Topics : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    const std::string name = info.info.topicName().to_string();
    std::lock_guard<std::mutex> lock(mutex_);
    if (seen_.insert(name).second) std::printf("topic %s\n", name.c_str()), std::fflush(stdout);
  }

 private:
  std::mutex mutex_;
  std::set<std::string> seen_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DOMAIN SECONDS\n", argv[0]);
    return 2;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  Topics topics;
  fdds::DomainParticipant* p = nullptr;
  if (const char* profile = std::getenv("LANDSIM_DDS_PROFILE")) {
    if (factory->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK) {
      std::fprintf(stderr, "landsim-topic-probe: cannot load %s\n", profile);
      return 1;
    }
    p = factory->create_participant_with_profile(std::atoi(argv[1]), "landsim", &topics, fdds::StatusMask::none());
  } else {
    p = factory->create_participant(std::atoi(argv[1]), fdds::PARTICIPANT_QOS_DEFAULT, &topics, fdds::StatusMask::none());
  }
  if (!p) {
    std::fprintf(stderr, "landsim-topic-probe: no participant\n");
    return 1;
  }
  fdds::TypeSupport type(new landsim::msg::VehicleStatePubSubType());
  type.register_type(p);
  fdds::Topic* topic = p->create_topic("landsim/vehicle_state", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Subscriber* subscriber = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataReader* reader = subscriber->create_datareader(topic, fdds::DATAREADER_QOS_DEFAULT);
  std::this_thread::sleep_for(std::chrono::duration<double>(std::atof(argv[2])));
  subscriber->delete_datareader(reader);
  p->delete_subscriber(subscriber);
  p->delete_topic(topic);
  factory->delete_participant(p);
  return 0;
}
