// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/trim/grid_range.h"

namespace aerolpv {
namespace {

void expect_error(std::string_view text, const std::string& fragment) {
  try {
    parse_range(text);
    ADD_FAILURE() << "expected InputError for '" << text << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TrimGridRange, InclusiveStopWithoutAccumulatedRounding) {
  const std::vector<double> a = parse_range("-2:12:0.1");
  ASSERT_EQ(a.size(), 141u);
  EXPECT_EQ(a.front(), -2.0);
  EXPECT_EQ(a.back(), 12.0);
  EXPECT_DOUBLE_EQ(a[23], -2.0 + 23 * 0.1);
  EXPECT_EQ(parse_range("120:300:1").size(), 181u);
  EXPECT_EQ(parse_range("0:1:0.3"), (std::vector<double>{0.0, 0.3, 0.6, 0.8999999999999999}));
  EXPECT_EQ(parse_range("5:5:1"), std::vector<double>{5.0});
}

TEST(TrimGridRange, SingleNumbersAndLists) {
  EXPECT_EQ(parse_range("7000"), std::vector<double>{7000.0});
  EXPECT_EQ(parse_range(" 7000 , 9000,10000 "), (std::vector<double>{7000.0, 9000.0, 10000.0}));
  EXPECT_EQ(parse_range("1:3:1,10"), (std::vector<double>{1.0, 2.0, 3.0, 10.0}));
  EXPECT_EQ(parse_range("+2.5e3"), std::vector<double>{2500.0});
}

TEST(TrimGridRange, BadRangesThrow) {
  expect_error("", "empty");
  expect_error("1:2:0", "step = 0 must be positive");
  expect_error("1:2:-1", "must be positive");
  expect_error("5:1:1", "start = 5 is greater than stop = 1");
  expect_error("a:2:1", "start 'a' is not a finite number");
  expect_error("1:2:x", "step 'x'");
  expect_error("1:2", "three numbers");
  expect_error("1:2:3:4", "three numbers");
  expect_error("nan", "not a finite number");
  expect_error("1:inf:1", "not a finite number");
  expect_error("0:2e6:1", "more than 1000000 points");
  expect_error("0:1e300:1e-300", "more than 1000000 points");
  expect_error("3,2", "not strictly increasing");
  expect_error("1:3:1,3", "not strictly increasing");
  expect_error("12abc", "not a finite number");
}

}  // namespace
}  // namespace aerolpv
