add_executable(anyact main.cc verbs.cc echo.cc bench_transport.cc udp_pingpong.cc sim_nav.cc datagen_nav.cc datagen_nav_frames.cc eval_nav.cc
  sim_arm.cc arm_jobs.cc eval_arm.cc datagen_arm.cc dataset_settings.cc stop_signals.cc)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
target_link_libraries(anyact PRIVATE anyact_transport anyact_planar_nav anyact_mujoco_arm anyact_datasets anyact_core CLI11::CLI11
                      ${OpenCV_LIBS})
anyact_warnings(anyact)
# The LAM trainer links libtorch through anyact_lam; no other verb includes torch.
target_sources(anyact PRIVATE train_lam.cc train_lam_options.cc label.cc features.cc lam_inspect.cc lam_probe.cc lam_curves.cc training_run.cc train_loop.cc trained_backbone.cc train_policy.cc train_actions.cc
  line_plot.cc)
target_link_libraries(anyact PRIVATE anyact_lam)
# The distributed system's verbs: the server, a robot client, models folders, launch files.
target_sources(anyact PRIVATE serve.cc client.cc top.cc models_init.cc instruction_texts.cc launch.cc launch_file.cc
  eval_episodes.cc episode_videos.cc eval_offline.cc eval_open_loop.cc eval_live.cc datagen_robot.cc
  new_robot.cc bench_e2e.cc bench_liveliness.cc output_paths.cc)
target_link_libraries(anyact PRIVATE anyact_policy_server anyact_sdk anyact_robots anyact_decoders anyact_policy
                      yaml-cpp)
# Manifests record the revision of the tree the binary was built from.
set_source_files_properties(training_run.cc PROPERTIES COMPILE_DEFINITIONS
                            ANYACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
