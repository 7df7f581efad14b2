# Embodiments: the spec loader (one home per robot), the SDK's pure logic and runner, and one
# folder per robot.
add_library(anyact_embodiment_spec sdk/embodiment_spec.cc)
target_include_directories(anyact_embodiment_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_embodiment_spec PUBLIC anyact_core anyact_transport PRIVATE yaml-cpp)
target_compile_definitions(anyact_embodiment_spec PRIVATE
  ANYACT_EMBODIMENTS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
anyact_warnings(anyact_embodiment_spec)

# Pure logic of the runner: time is an input, no DDS.
add_library(anyact_sdk_logic sdk/chunk_ensembler.cc sdk/reply_matcher.cc sdk/deadline_watchdog.cc
            sdk/token_history.cc)
target_include_directories(anyact_sdk_logic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_sdk_logic PUBLIC anyact_core)
anyact_warnings(anyact_sdk_logic)

# The runner: DDS, pipeline, deadlines and clocks, around a robot's decoder and environment.
add_library(anyact_sdk sdk/runner.cc)
target_include_directories(anyact_sdk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_sdk PUBLIC anyact_sdk_logic anyact_embodiment_spec anyact_transport)
anyact_warnings(anyact_sdk)

# Robots with a binding of their own (robot_binding.h): one line each. `anyact new robot NAME`
# adds the line; the folder's CMakeLists.txt builds the library anyact_robot_NAME.
set(ANYACT_ROBOT_NAMES "")
macro(anyact_robot name)
  add_subdirectory(${name})
  list(APPEND ANYACT_ROBOT_NAMES ${name})
endmacro()
anyact_robot(template)
anyact_robot(diff_drive)

# The registry: each registered robot's binding, else the binding its spec's kind calls for.
set(robot_decls "")
set(robot_rows "")
foreach(name IN LISTS ANYACT_ROBOT_NAMES)
  string(APPEND robot_decls "RobotBinding Robot_${name}();\n")
  string(APPEND robot_rows "      {\"${name}\", &Robot_${name}},\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/registered_robots.cc CONTENT
"// Generated from the anyact_robot() lines of embodiments/CMakeLists.txt.
#include <map>
#include <string>

#include \"embodiments/robot_binding.h\"

namespace anyact::embodiments::registered {
${robot_decls}
const std::map<std::string, RobotBinding (*)()>& Bindings() {
  static const std::map<std::string, RobotBinding (*)()> bindings = {
${robot_rows}  };
  return bindings;
}
}  // namespace anyact::embodiments::registered
")
add_library(anyact_robots robots.cc ${CMAKE_CURRENT_BINARY_DIR}/registered_robots.cc)
target_include_directories(anyact_robots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_robots PUBLIC anyact_embodiment_spec PRIVATE anyact_mujoco_arm anyact_planar_nav)
foreach(name IN LISTS ANYACT_ROBOT_NAMES)
  target_link_libraries(anyact_robots PRIVATE anyact_robot_${name})
endforeach()
anyact_warnings(anyact_robots)

# `anyact client --record`: the runner's episodes as demos of the HDF5 dataset layout. Linked
# through the runner, so whoever runs episodes can record them.
add_library(anyact_episode_recorder sdk/episode_recorder.cc)
target_include_directories(anyact_episode_recorder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_episode_recorder PUBLIC anyact_embodiment_spec anyact_sdk_logic anyact_datasets)
anyact_warnings(anyact_episode_recorder)
target_link_libraries(anyact_sdk PUBLIC anyact_episode_recorder)
