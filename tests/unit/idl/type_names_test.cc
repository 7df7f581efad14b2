// Both generators must give every wire type the same DDS type name: matching across vendors
// falls back to the name alone once TypeObjects are off.

#include <gtest/gtest.h>

#include "anyact.h"                 // idlc
#include "idl/anyactPubSubTypes.h"  // fastddsgen
#include "transport/messages.h"

namespace {

#define ANYACT_TYPE_NAME_TEST(T)                                               \
  TEST(TypeNamesTest, T) {                                                     \
    anyact::wire::T##PubSubType fast;                                          \
    EXPECT_STREQ(fast.getName(), anyact_wire_##T##_desc.m_typename);           \
    EXPECT_STREQ(fast.getName(), anyact::msg::WireTypeName<anyact::msg::T>()); \
  }
ANYACT_WIRE_TYPES(ANYACT_TYPE_NAME_TEST)

}  // namespace
