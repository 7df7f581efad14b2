anyact_test(embodiment_spec_test
  SOURCES sdk/embodiment_spec_test.cc
  LIBS anyact_embodiment_spec anyact_mujoco_arm anyact_planar_nav
  LABELS unit)
target_compile_definitions(embodiment_spec_test PRIVATE ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

anyact_test(sdk_logic_test
  SOURCES sdk/chunk_ensembler_test.cc sdk/reply_matcher_test.cc sdk/deadline_watchdog_test.cc
  LIBS anyact_sdk_logic
  LABELS unit)
