#pragma once
// The field list of every wire type, in IDL order, by kind; each backend's conversion expands it
// with its own accessors, so the list of fields is written once. Fields whose conversion is not
// one-to-one (LatentAction's embeddings, EpisodeEvent's metrics) are handled beside the lists.
//   S: scalar   STR: bounded string   E: enum carried as an octet
//   SEQ: sequence of the same element type   TOK: the 4 latent tokens (octet[4])

#define ANYACT_FIELDS_Observation(S, STR, E, SEQ, TOK) \
  S(embodiment_id)                                     \
  S(episode_id)                                        \
  S(step)                                              \
  S(request_id)                                        \
  S(stamp_ns)                                          \
  STR(instruction)                                     \
  S(image_width)                                       \
  S(image_height)                                      \
  S(image_channels) E(image_encoding) SEQ(image) SEQ(proprio) S(has_history) TOK(history_tokens)

#define ANYACT_FIELDS_LatentAction(S, STR, E, SEQ, TOK) \
  S(embodiment_id)                                      \
  S(episode_id)                                         \
  S(step)                                               \
  S(request_id)                                         \
  TOK(tokens)                                           \
  S(embed_dim)                                          \
  S(num_visual) E(precision) STR(model_version) S(server_stamp_ns) S(queue_us) S(model_us)

#define ANYACT_FIELDS_EmbodimentInfo(S, STR, E, SEQ, TOK) \
  S(embodiment_id)                                        \
  STR(name)                                               \
  E(kind)                                                 \
  S(action_dim)                                           \
  S(chunk_size)                                           \
  S(control_rate_hz) STR(camera) S(image_width) S(image_height) STR(decoder_version) S(stamp_ns)

#define ANYACT_FIELDS_ServerStatus(S, STR, E, SEQ, TOK) \
  S(server_id)                                          \
  STR(model_version)                                    \
  E(state)                                              \
  S(queue_depth)                                        \
  S(requests_served)                                    \
  S(requests_rejected) S(batches) S(mean_batch_size) S(latency_p50_ms) S(latency_p99_ms) S(stamp_ns)

#define ANYACT_FIELDS_EpisodeEvent(S, STR, E, SEQ, TOK) \
  S(embodiment_id)                                      \
  S(episode_id) E(event) STR(suite) STR(task) S(trial) S(success) S(steps) S(stamp_ns)

#define ANYACT_FIELDS_ActionChunk(S, STR, E, SEQ, TOK) \
  S(embodiment_id)                                     \
  S(episode_id) S(step) S(request_id) S(action_dim) S(chunk_size) SEQ(actions) S(stamp_ns)

#define ANYACT_FIELDS_Ping(S, STR, E, SEQ, TOK) S(sender_id) S(seq) S(stamp_ns) SEQ(payload)
