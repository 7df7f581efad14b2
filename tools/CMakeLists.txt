add_executable(anyact main.cc verbs.cc echo.cc bench_transport.cc udp_pingpong.cc)
target_link_libraries(anyact PRIVATE anyact_transport anyact_core CLI11::CLI11)
anyact_warnings(anyact)
