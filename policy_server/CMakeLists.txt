# The policy server: the request queue (pure logic), and the process that hosts the models.
add_library(anyact_batcher batcher.cc)
target_include_directories(anyact_batcher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_batcher PUBLIC anyact_core anyact_transport)
anyact_warnings(anyact_batcher)

# The model host is the server's only libtorch translation unit.
add_library(anyact_policy_server model_host.cc server.cc)
target_include_directories(anyact_policy_server PUBLIC ${PROJECT_SOURCE_DIR})
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(anyact_policy_server PUBLIC anyact_batcher anyact_transport
                      PRIVATE anyact_policy anyact_lam ${OpenCV_LIBS})
anyact_warnings(anyact_policy_server)
