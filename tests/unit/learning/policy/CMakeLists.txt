# The generalist policy and its training data, at tiny sizes.
anyact_test(policy_unit_test
  SOURCES latent_policy_test.cc random_shift_test.cc step_data_test.cc
  LIBS anyact_policy anyact_datasets
  LABELS unit)

anyact_test(decoders_unit_test
  SOURCES ../decoders/latent_decoder_test.cc ../decoders/proprio_features_test.cc
  LIBS anyact_decoders
  LABELS unit)
