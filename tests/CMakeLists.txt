# Tests mirror the source tree. Labels: unit (no DDS, fast), integration (real processes over
# DDS on isolated domains), sim, slow. The default run (scripts/test.sh) takes unit|integration.

find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

add_library(anyact_test_samples STATIC integration/transport/samples.cc)
target_link_libraries(anyact_test_samples PUBLIC anyact_transport)
target_include_directories(anyact_test_samples PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(transport_peer integration/transport/peer.cc)
target_link_libraries(transport_peer PRIVATE anyact_test_samples)
set_target_properties(transport_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
anyact_warnings(transport_peer)

anyact_test(transport_interop_test
  SOURCES integration/transport/interop_test.cc integration/transport/writer_test.cc
          integration/transport/shared_memory_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 180)
target_compile_definitions(transport_interop_test PRIVATE
  ANYACT_PEER_PATH="$<TARGET_FILE:transport_peer>")
add_dependencies(transport_interop_test transport_peer)

anyact_test(core_unit_test
  SOURCES unit/core/log_throttle_test.cc
  LIBS anyact_core
  LABELS unit)

anyact_test(transport_unit_test
  SOURCES unit/transport/validate_test.cc unit/transport/fp16_test.cc
          unit/transport/config_test.cc unit/transport/reader_core_test.cc
          unit/transport/image_header_test.cc unit/transport/drop_counter_test.cc
  LIBS anyact_test_samples ${OpenCV_LIBS}
  LABELS unit)
target_include_directories(transport_unit_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

anyact_test(idl_type_names_test
  SOURCES unit/idl/type_names_test.cc
  LIBS anyact_transport anyact_wire_fastdds anyact_wire_cyclonedds
  LABELS unit)

anyact_test(tools_echo_test
  SOURCES integration/tools/echo_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 120)
target_compile_definitions(tools_echo_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_echo_test anyact)

# Needs root (network namespaces); skips itself otherwise.
anyact_test(transport_network_test
  SOURCES integration/transport/network_discovery_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 150)
target_compile_definitions(transport_network_test PRIVATE
  ANYACT_PEER_PATH="$<TARGET_FILE:transport_peer>" ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(transport_network_test transport_peer anyact)

anyact_test(planar_nav_unit_test
  SOURCES unit/sim_clients/planar_nav/metrics_test.cc unit/sim_clients/planar_nav/world_test.cc
          unit/sim_clients/planar_nav/geodesic_test.cc
          unit/sim_clients/planar_nav/episodes_test.cc unit/sim_clients/planar_nav/instructions_test.cc
          unit/sim_clients/planar_nav/walkers_test.cc unit/sim_clients/planar_nav/pursuit_expert_test.cc
          unit/sim_clients/planar_nav/observation_test.cc
          unit/sim_clients/planar_nav/evaluate_test.cc
  LIBS anyact_planar_nav
  LABELS unit)

# Benchmarks: programs that print tables, not tests.
find_package(benchmark REQUIRED)
add_executable(planar_nav_bench bench/planar_nav_bench.cc)
target_link_libraries(planar_nav_bench PRIVATE anyact_planar_nav benchmark::benchmark)
set_target_properties(planar_nav_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
anyact_warnings(planar_nav_bench)

anyact_test(dataset_unit_test
  SOURCES unit/learning/datasets/hdf5_dataset_test.cc unit/learning/datasets/latent_labels_test.cc
          unit/learning/datasets/patch_features_test.cc
  LIBS anyact_datasets
  LABELS unit)
add_subdirectory(unit/learning/lam)
add_subdirectory(unit/learning/policy)

anyact_test(tools_train_policy_test
  SOURCES integration/tools/train_policy_test.cc
  LIBS anyact_datasets anyact_core
  LABELS integration TIMEOUT 600)
target_compile_definitions(tools_train_policy_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_train_policy_test anyact)

anyact_test(tools_datagen_nav_test
  SOURCES integration/tools/datagen_nav_test.cc integration/tools/eval_nav_test.cc
  LIBS anyact_planar_nav anyact_datasets
  LABELS integration TIMEOUT 300)
target_compile_definitions(tools_datagen_nav_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_datagen_nav_test anyact)

anyact_test(tools_datagen_arm_test
  SOURCES integration/tools/datagen_arm_test.cc integration/tools/eval_arm_test.cc
  LIBS anyact_datasets anyact_core
  LABELS integration TIMEOUT 600)
target_compile_definitions(tools_datagen_arm_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_datagen_arm_test anyact)

anyact_test(tools_lam_test
  SOURCES integration/tools/lam_tools_test.cc
  LIBS anyact_datasets anyact_core ${OpenCV_LIBS}
  LABELS integration TIMEOUT 900)
target_include_directories(tools_lam_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(tools_lam_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_lam_test anyact)

anyact_test(mujoco_arm_unit_test
  SOURCES unit/sim_clients/mujoco_arm/ik_controller_test.cc
          unit/sim_clients/mujoco_arm/offscreen_renderer_test.cc
          unit/sim_clients/mujoco_arm/arm_robot_test.cc
          unit/sim_clients/mujoco_arm/predicates_test.cc
          unit/sim_clients/mujoco_arm/arm_scene_test.cc
          unit/sim_clients/mujoco_arm/scene_goal_test.cc
          unit/sim_clients/mujoco_arm/expert_episode_test.cc
          unit/sim_clients/mujoco_arm/perturbation_test.cc
          unit/sim_clients/mujoco_arm/embodiment_spec_test.cc
          unit/sim_clients/mujoco_arm/arm_designs_test.cc
  LIBS anyact_mujoco_arm yaml-cpp
  LABELS unit)
target_compile_definitions(mujoco_arm_unit_test PRIVATE ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(mujoco_arm_bench bench/mujoco_arm_bench.cc)
target_link_libraries(mujoco_arm_bench PRIVATE anyact_mujoco_arm benchmark::benchmark)
set_target_properties(mujoco_arm_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
anyact_warnings(mujoco_arm_bench)

add_subdirectory(unit/embodiments)
add_subdirectory(unit/policy_server)
add_subdirectory(unit/sim_clients/environments)

anyact_test(tools_launch_test
  SOURCES integration/tools/launch_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 900)
target_compile_definitions(tools_launch_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_launch_test anyact)

# A raw Fast DDS peer that sends corrupted Observation bytes (no anyact transport in between).
add_executable(raw_observation_peer integration/tools/raw_observation_peer.cc)
target_link_libraries(raw_observation_peer PRIVATE anyact_transport anyact_wire_fastdds)
set_target_properties(raw_observation_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
anyact_warnings(raw_observation_peer)

anyact_test(tools_faults_test
  SOURCES integration/tools/faults_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 600)
target_compile_definitions(tools_faults_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>"
  ANYACT_RAW_PEER="$<TARGET_FILE:raw_observation_peer>")
add_dependencies(tools_faults_test anyact raw_observation_peer)

anyact_test(tools_bench_e2e_test
  SOURCES integration/tools/bench_e2e_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 600)
target_compile_definitions(tools_bench_e2e_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_bench_e2e_test anyact)

anyact_test(tools_eval_live_test
  SOURCES integration/tools/eval_live_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 600)
target_compile_definitions(tools_eval_live_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_eval_live_test anyact)

# A robot started before its server waits for it.
anyact_test(tools_server_wait_test
  SOURCES integration/tools/server_wait_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 300)
target_compile_definitions(tools_server_wait_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_server_wait_test anyact)

# `anyact client --record` against a real server: read back, replayed to the live final state.
anyact_test(tools_record_test
  SOURCES integration/tools/record_test.cc
  LIBS anyact_test_samples anyact_datasets anyact_mujoco_arm anyact_planar_nav anyact_episode_recorder
  LABELS integration TIMEOUT 600)
target_compile_definitions(tools_record_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_record_test anyact)

# The client's clocks against a real server: wall clock holds little, sim clock is deterministic.
anyact_test(tools_clock_test
  SOURCES integration/tools/clock_test.cc
  LIBS anyact_test_samples anyact_datasets anyact_planar_nav
  LABELS integration TIMEOUT 900)
target_compile_definitions(tools_clock_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>")
add_dependencies(tools_clock_test anyact)

add_executable(policy_bench bench/policy_bench.cc)
target_link_libraries(policy_bench PRIVATE anyact_policy anyact_decoders benchmark::benchmark)
set_target_properties(policy_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
anyact_warnings(policy_bench)

# The shipped models still reach their recorded results (models/regression.yaml).
foreach(kind fast slow)
  if(kind STREQUAL "slow")
    set(label slow)
    set(slow 1)
  else()
    set(label integration)
    set(slow 0)
  endif()
  anyact_test(shipped_models_${kind}_test
    SOURCES integration/models/shipped_models_test.cc
    LIBS anyact_core yaml-cpp
    LABELS ${label} TIMEOUT 900)
  target_compile_definitions(shipped_models_${kind}_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>"
                             ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANYACT_SLOW=${slow})
  add_dependencies(shipped_models_${kind}_test anyact)
endforeach()

# The client runner with a real participant and no server.
anyact_test(sdk_runner_test
  SOURCES integration/embodiments/sdk/runner_test.cc
  LIBS anyact_sdk anyact_test_samples
  LABELS integration TIMEOUT 120)

# The new-robot path: `anyact new robot` and `anyact datagen robot`.
anyact_test(new_robot_test
  SOURCES integration/embodiments/new_robot_test.cc
  LIBS anyact_embodiment_spec anyact_datasets anyact_decoders anyact_core
  LABELS integration TIMEOUT 300)
target_compile_definitions(new_robot_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>"
                           ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(new_robot_test anyact)

# Every verb's bad option values: exit code 2 and a message naming the option, before any work.
anyact_test(tools_bad_options_test
  SOURCES integration/tools/bad_options_test.cc
  LIBS anyact_test_samples
  LABELS integration TIMEOUT 300)
target_compile_definitions(tools_bad_options_test PRIVATE ANYACT_BIN="$<TARGET_FILE:anyact>"
                           ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tools_bad_options_test anyact)
