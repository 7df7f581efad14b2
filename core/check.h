#pragma once
// ANYACT_CHECK: an always-on invariant check. A failure is a bug in anyact, never bad input:
// it prints where and aborts. Bad input gets a Status or a ConfigError instead.

#include <cstdio>
#include <cstdlib>

#define ANYACT_CHECK(cond)                                                          \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)
