# The MuJoCo arm simulators (LIBERO mirror).
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(anyact_mujoco_arm mujoco_model.cc arm_designs.cc scene_xml.cc arm_robot.cc ik_controller.cc
  offscreen_renderer.cc predicates.cc)
target_include_directories(anyact_mujoco_arm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_mujoco_arm PUBLIC anyact_core mujoco::mujoco PRIVATE Eigen3::Eigen PkgConfig::OSMESA)
anyact_warnings(anyact_mujoco_arm)
