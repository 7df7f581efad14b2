add_library(anyact_core allocator.cc log.cc log_throttle.cc progress.cc subprocess.cc)
target_include_directories(anyact_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_core PUBLIC fmt::fmt PRIVATE spdlog::spdlog)
anyact_warnings(anyact_core)
