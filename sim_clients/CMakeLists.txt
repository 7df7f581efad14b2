add_subdirectory(planar_nav)
add_subdirectory(mujoco_arm)
