// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/expected.h"

#include <gtest/gtest.h>

#include <string>

namespace hf {
namespace {

Expected<int> parsed(bool ok) {
  if (!ok) return makeError(ErrorCode::BadParameter, "count: not a number");
  return 7;
}

Expected<void> checked(bool ok) {
  if (!ok) return makeError(ErrorCode::BadDocument, "curves: empty");
  return {};
}

TEST(Expected, ValueHoldsTheValue) {
  const auto r = parsed(true);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r.value(), 7);
  EXPECT_EQ(r.value_or(3), 7);
}

TEST(Expected, ErrorHoldsCodeAndMessage) {
  const auto r = parsed(false);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::BadParameter);
  EXPECT_EQ(r.error().message, "count: not a number");
  EXPECT_EQ(r.value_or(3), 3);
  EXPECT_THROW((void)r.value(), BadExpectedAccess);
}

TEST(Expected, VoidSuccessAndFailure) {
  EXPECT_TRUE(checked(true).has_value());
  const auto r = checked(false);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::BadDocument);
  EXPECT_EQ(r.error().message, "curves: empty");
  try {
    r.value();
    FAIL() << "value() of an error did not throw";
  } catch (const BadExpectedAccess& e) {
    EXPECT_EQ(e.error().message, "curves: empty");
  }
}

// Issue 10: `Expected<void>::error()` on a success used to return a default `Error` (BadFormat, no
// message), reporting a failure that did not happen. It is a precondition now.
TEST(ExpectedDeathTest, VoidErrorOnSuccessIsAPreconditionViolation) {
#if !defined(NDEBUG) || defined(HF_ENABLE_ASSERTS)
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Expected<void> ok;
  EXPECT_DEATH((void)ok.error(), "Expected<void>::error\\(\\) called on a success");
#else
  GTEST_SKIP() << "HF_ASSERT is compiled out in this build";
#endif
}

TEST(ExpectedDeathTest, ValueErrorOnValueIsAPreconditionViolation) {
#if !defined(NDEBUG) || defined(HF_ENABLE_ASSERTS)
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Expected<int> ok = 1;
  EXPECT_DEATH((void)ok.error(), "Expected::error\\(\\) called on a value");
#else
  GTEST_SKIP() << "HF_ASSERT is compiled out in this build";
#endif
}

}  // namespace
}  // namespace hf
