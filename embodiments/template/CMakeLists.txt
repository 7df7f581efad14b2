# This robot's binding, registered by the line anyact_robot(template) in
# embodiments/CMakeLists.txt. Link what your simulator or driver needs as PRIVATE libraries.
add_library(anyact_robot_template STATIC binding.cc)
target_include_directories(anyact_robot_template PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_robot_template PUBLIC anyact_embodiment_spec anyact_core)
anyact_warnings(anyact_robot_template)
