// EXPECT_THROWS_WITH(statement, Exception, "part", ...): `statement` throws `Exception` whose
// message contains every part (in the manner of Drake's DRAKE_EXPECT_THROWS_MESSAGE). Shared
// by the tests that match exceptions by message.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace supportbench::testing {

// Expects every string of `parts` inside `message`.
inline void ExpectMessageHas(const std::string& message, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos)
        << "message: " << message << "\nlacks: " << part;
  }
}

}  // namespace supportbench::testing

#define EXPECT_THROWS_WITH(statement, Ex, ...)                            \
  do {                                                                    \
    try {                                                                 \
      statement;                                                          \
      ADD_FAILURE() << "no " #Ex " from " #statement;                     \
    } catch (const Ex& e) {                                               \
      ::supportbench::testing::ExpectMessageHas(e.what(), {__VA_ARGS__}); \
    }                                                                     \
  } while (0)
