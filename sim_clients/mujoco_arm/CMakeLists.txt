# The MuJoCo arm simulators (LIBERO mirror).
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(anyact_mujoco_arm mujoco_model.cc arm_designs.cc scene_xml.cc arm_robot.cc ik_controller.cc
  offscreen_renderer.cc camera_motion.cc distractors.cc predicates.cc scene_objects.cc catalogue.cc arm_scene.cc scripted_expert.cc
  expert_episode.cc perturbation.cc arm_environment.cc suites.cc suite_spatial.cc suite_object.cc suite_goal.cc suite_long.cc)
target_include_directories(anyact_mujoco_arm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_mujoco_arm PUBLIC anyact_core anyact_datasets mujoco::mujoco PRIVATE Eigen3::Eigen PkgConfig::OSMESA)
anyact_warnings(anyact_mujoco_arm)
