add_executable(anyact main.cc verbs.cc echo.cc bench_transport.cc udp_pingpong.cc sim_nav.cc datagen_nav.cc datagen_nav_frames.cc eval_nav.cc)
find_package(OpenCV REQUIRED COMPONENTS core videoio)
target_link_libraries(anyact PRIVATE anyact_transport anyact_planar_nav anyact_datasets anyact_core CLI11::CLI11
                      ${OpenCV_LIBS})
anyact_warnings(anyact)
