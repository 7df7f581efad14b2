# The generalist latent-token policy and the models folder it ships in.
add_library(anyact_model_folder model_folder.cc)
target_include_directories(anyact_model_folder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_model_folder PUBLIC anyact_core PRIVATE yaml-cpp)
anyact_warnings(anyact_model_folder)

# Only the server's model host, training and `models init` include these torch headers.
add_library(anyact_policy latent_policy.cc random_shift.cc step_data.cc)
target_include_directories(anyact_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_policy PUBLIC anyact_core anyact_lam anyact_model_folder)
anyact_warnings(anyact_policy)
