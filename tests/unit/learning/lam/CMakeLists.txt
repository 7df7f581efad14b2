# Latent action model: frame pairs, code usage and the lr schedule (no libtorch) and the torch parts, at tiny sizes.
anyact_test(lam_frame_pairs_test
  SOURCES frame_pairs_test.cc code_usage_test.cc lr_schedule_test.cc
  LIBS anyact_lam
  LABELS unit)

anyact_test(lam_unit_test
  SOURCES vector_quantizer_test.cc word_tokenizer_test.cc patch_backbone_test.cc
          latent_action_model_test.cc pair_dataset_test.cc token_probe_test.cc
          policy_probe_test.cc
  LIBS anyact_lam
  LABELS unit)
