# Vendor-neutral API; the backends' vendor headers stay private to this library.
add_library(anyact_transport
  validate.cc image_header.cc describe.cc fp16.cc embedding_codec.cc qos.cc reader_core.cc participant.cc
  cyclonedds/convert.cc cyclonedds/domain.cc cyclonedds/drop_counter.cc cyclonedds/participant.cc
  cyclonedds/raw_pingpong.cc
  fastdds/convert.cc fastdds/participant.cc fastdds/lossy_transport.cc)
target_include_directories(anyact_transport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_transport PUBLIC anyact_core Threads::Threads
                      PRIVATE anyact_wire_fastdds anyact_wire_cyclonedds)
anyact_warnings(anyact_transport)
