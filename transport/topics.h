#pragma once
// Topic names and the QoS profile each topic uses. Versioned: a schema change is a new topic.

#include "transport/messages.h"
#include "transport/qos.h"

namespace anyact::transport {

inline constexpr char kObservationTopic[] = "anyact/v1/observation";
inline constexpr char kLatentActionTopic[] = "anyact/v1/latent_action";
inline constexpr char kEmbodimentInfoTopic[] = "anyact/v1/embodiment_info";
inline constexpr char kServerStatusTopic[] = "anyact/v1/server_status";
inline constexpr char kEpisodeEventTopic[] = "anyact/v1/episode_event";
inline constexpr char kActionChunkTopic[] = "anyact/v1/action_chunk";
inline constexpr char kPingTopic[] = "anyact/v1/ping";
inline constexpr char kPongTopic[] = "anyact/v1/pong";

// The standard topic of each message type and its profile, for tools that work by topic name.
template <typename T>
struct TopicOf;
template <>
struct TopicOf<msg::Observation> {
  static constexpr const char* kName = kObservationTopic;
  static Qos Profile() { return CommandQos(); }
};
template <>
struct TopicOf<msg::LatentAction> {
  static constexpr const char* kName = kLatentActionTopic;
  static Qos Profile() { return CommandQos(); }
};
template <>
struct TopicOf<msg::EmbodimentInfo> {
  static constexpr const char* kName = kEmbodimentInfoTopic;
  static Qos Profile() { return StatusQos(); }
};
template <>
struct TopicOf<msg::ServerStatus> {
  static constexpr const char* kName = kServerStatusTopic;
  static Qos Profile() { return StatusQos(); }
};
template <>
struct TopicOf<msg::EpisodeEvent> {
  static constexpr const char* kName = kEpisodeEventTopic;
  static Qos Profile() { return EventQos(); }
};
template <>
struct TopicOf<msg::ActionChunk> {
  static constexpr const char* kName = kActionChunkTopic;
  static Qos Profile() { return SensorQos(); }
};
template <>
struct TopicOf<msg::Ping> {
  static constexpr const char* kName = kPingTopic;
  static Qos Profile() { return StreamQos(); }
};

}  // namespace anyact::transport
