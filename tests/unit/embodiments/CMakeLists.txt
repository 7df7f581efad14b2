anyact_test(embodiment_spec_test
  SOURCES sdk/embodiment_spec_test.cc
  LIBS anyact_embodiment_spec anyact_mujoco_arm anyact_planar_nav
  LABELS unit)
target_compile_definitions(embodiment_spec_test PRIVATE ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

anyact_test(sdk_logic_test
  SOURCES sdk/chunk_ensembler_test.cc sdk/reply_matcher_test.cc sdk/deadline_watchdog_test.cc
          sdk/token_history_test.cc
  LIBS anyact_sdk_logic
  LABELS unit)

# Every registered robot (each folder of embodiments/ with a spec.yaml), without DDS.
anyact_test(robot_conformance_test
  SOURCES robot_conformance_test.cc
  LIBS anyact_robots anyact_decoders anyact_model_folder anyact_transport
  LABELS unit TIMEOUT 300)

# The registry of robot bindings.
anyact_test(robots_test
  SOURCES robots_test.cc
  LIBS anyact_robots
  LABELS unit)

anyact_test(episode_recorder_test
  SOURCES sdk/episode_recorder_test.cc
  LIBS anyact_episode_recorder anyact_transport
  LABELS unit)
