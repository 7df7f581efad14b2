#pragma once
// Fault injection for tests: a UDP transport that drops a share of the datagrams it sends, the
// counterpart of Cyclone DDS's Internal/Test/XmitLossiness. Never used when test_loss is 0.

#include <cstdint>
#include <memory>

#include <fastdds/rtps/transport/TransportDescriptorInterface.h>

namespace anyact::transport::fast {

std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> MakeLossyTransport(
    std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> inner, double loss);

// Datagrams the lossy transports of this process were given and dropped, so far.
struct LossyCounts {
  uint64_t sent = 0, dropped = 0;
};
LossyCounts LossyTransportCounts();

}  // namespace anyact::transport::fast
