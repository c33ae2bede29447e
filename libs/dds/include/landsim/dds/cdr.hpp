#pragma once
// A sample as DDS carries it (issue 16, docs/recording.md): its serialized payload — the 4-byte encapsulation
// header, then CDR — made and read by the topic's generated PubSubType, the same code a writer and a reader run.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "landsim/dds/topics.hpp"

namespace landsim::dds {

// Serializes samples of T one after the other into a buffer of the caller's, through one payload kept from sample
// to sample: no allocation a sample (the recorder's taps: services/recorder/topic_recorder.hpp).
template <class T>
class Serializer {
 public:
  Serializer() : payload_(type_.m_typeSize) {}
  // Appends the sample's payload to `out`; its size.
  std::size_t append(const T& sample, std::vector<std::uint8_t>& out) {
    // Grown for a sample larger than the type's estimate (an unbounded sequence's is 100 elements), kept after.
    const std::uint32_t need = type_.getSerializedSizeProvider(const_cast<T*>(&sample))();
    if (need > payload_.max_size) payload_.reserve(need);
    payload_.length = 0;
    payload_.pos = 0;
    if (!type_.serialize(const_cast<T*>(&sample), &payload_))
      throw std::runtime_error(std::string("cannot serialize a sample of ") + Topic<T>::name);
    out.insert(out.end(), payload_.data, payload_.data + payload_.length);
    // Zero again what was written: CDR skips its alignment padding, which must be zeros (as in a new payload) and
    // not the last sample's bytes — the recorded bytes are the written ones only if they are.
    std::memset(payload_.data, 0, payload_.length);
    return payload_.length;
  }

 private:
  typename Topic<T>::PubSub type_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

template <class T>
std::vector<std::uint8_t> serialized(const T& sample) {
  std::vector<std::uint8_t> out;
  Serializer<T>().append(sample, out);
  return out;
}

template <class T>
T deserialized(const std::uint8_t* data, std::size_t size) {
  typename Topic<T>::PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::copy(data, data + size, payload.data);
  payload.length = static_cast<std::uint32_t>(size);
  T sample;
  if (!type.deserialize(&payload, &sample))
    throw std::runtime_error(std::string("a malformed sample of ") + Topic<T>::name + " (" + std::to_string(size) +
                             " bytes)");
  return sample;
}

}  // namespace landsim::dds
