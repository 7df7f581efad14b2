# The environment bindings of both simulators (sim_clients/environment.h).
anyact_test(environment_test
  SOURCES arm_environment_test.cc nav_environment_test.cc
  LIBS anyact_mujoco_arm anyact_planar_nav
  LABELS unit)
