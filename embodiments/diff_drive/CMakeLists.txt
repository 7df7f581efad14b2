# This robot's binding, registered by the line anyact_robot(diff_drive) in
# embodiments/CMakeLists.txt. Link what your simulator or driver needs as PRIVATE libraries.
add_library(anyact_robot_diff_drive STATIC binding.cc)
target_include_directories(anyact_robot_diff_drive PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_robot_diff_drive PUBLIC anyact_embodiment_spec anyact_core PRIVATE anyact_planar_nav)
anyact_warnings(anyact_robot_diff_drive)
