anyact_test(batcher_test
  SOURCES batcher_test.cc
  LIBS anyact_batcher
  LABELS unit)
