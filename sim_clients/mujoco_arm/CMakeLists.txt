# The MuJoCo arm simulators (LIBERO mirror).
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED)

add_library(anyact_mujoco_arm mujoco_model.cc arm7.cc ik_controller.cc)
target_include_directories(anyact_mujoco_arm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_mujoco_arm PUBLIC anyact_core mujoco::mujoco PRIVATE Eigen3::Eigen)
anyact_warnings(anyact_mujoco_arm)
