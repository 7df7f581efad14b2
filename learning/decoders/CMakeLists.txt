# The per-embodiment action decoders over the policy's latent replies.
add_library(anyact_decoders latent_decoder.cc proprio_features.cc torch_decoder.cc)
target_include_directories(anyact_decoders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_decoders PUBLIC anyact_core anyact_lam anyact_embodiment_spec anyact_model_folder)
anyact_warnings(anyact_decoders)
