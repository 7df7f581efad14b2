# The latent action model (UniVLA section III-A), its patch backbone and frame-pair sampling, on
# libtorch's C++ frontend. Only LAM code and tools/train_lam.cc include these headers.
# GLOBAL: the imported torch targets must be visible where tests and tools link anyact_lam.
find_package(Torch REQUIRED GLOBAL)

add_library(anyact_lam STATIC frame_pairs.cc vector_quantizer.cc patch_backbone.cc
  word_tokenizer.cc lam_blocks.cc latent_action_model.cc pair_dataset.cc
  token_probe.cc probe_fit.cc policy_probe.cc lam_folder.cc latent_labeler.cc
  torch_threads.cc code_usage.cc lr_schedule.cc)
target_include_directories(anyact_lam PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_lam PUBLIC anyact_core anyact_datasets ${TORCH_LIBRARIES}
  PRIVATE anyact_embodiment_spec yaml-cpp)
anyact_warnings(anyact_lam)
