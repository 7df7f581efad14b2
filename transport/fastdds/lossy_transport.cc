#include "transport/fastdds/lossy_transport.h"

#include <atomic>
#include <mutex>
#include <random>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

namespace anyact::transport::fast {
namespace {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::LocatorsIterator;
using eprosima::fastrtps::rtps::octet;
using eprosima::fastrtps::rtps::SenderResource;

std::atomic<uint64_t> g_sent{0}, g_dropped{0};

class LossyDescriptor : public rtps::ChainingTransportDescriptor {
 public:
  LossyDescriptor(std::shared_ptr<rtps::TransportDescriptorInterface> inner, double loss)
      : ChainingTransportDescriptor(std::move(inner)), loss_(loss) {}
  rtps::TransportInterface* create_transport() const override;
  double loss() const { return loss_; }

 private:
  double loss_;
};

class LossyTransport : public rtps::ChainingTransport {
 public:
  explicit LossyTransport(const LossyDescriptor& d)
      : ChainingTransport(d), descriptor_(d), rng_(std::random_device{}()) {}

  rtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool send(SenderResource* low, const octet* data, uint32_t size, LocatorsIterator* begin,
            LocatorsIterator* end, const std::chrono::steady_clock::time_point& timeout) override {
    ++g_sent;
    {
      std::lock_guard lock(mu_);
      if (std::uniform_real_distribution<double>(0, 1)(rng_) < descriptor_.loss()) {
        ++g_dropped;
        return true;
      }
    }
    return low->send(data, size, begin, end, timeout);
  }

  void receive(rtps::TransportReceiverInterface* next, const octet* data, uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local,
               const eprosima::fastrtps::rtps::Locator_t& remote) override {
    next->OnDataReceived(data, size, local, remote);
  }

 private:
  LossyDescriptor descriptor_;
  std::mutex mu_;
  std::mt19937_64 rng_;
};

rtps::TransportInterface* LossyDescriptor::create_transport() const {
  return new LossyTransport(*this);
}

}  // namespace

std::shared_ptr<rtps::TransportDescriptorInterface> MakeLossyTransport(
    std::shared_ptr<rtps::TransportDescriptorInterface> inner, double loss) {
  return std::make_shared<LossyDescriptor>(std::move(inner), loss);
}

LossyCounts LossyTransportCounts() { return {g_sent.load(), g_dropped.load()}; }

}  // namespace anyact::transport::fast
