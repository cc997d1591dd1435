// SPDX-License-Identifier: Apache-2.0
// Generators shared by the property tests (tests/property/, rapidcheck).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>
#include <rapidcheck.h>

namespace aerolpv::property {

/// rc::detail::checkGTest (rapidcheck/gtest.h) with `cases` successful cases
/// instead of rapidcheck's default 100; RC_PARAMS="max_success=N" scales
/// every count by N / 100 (and RC_PARAMS="seed=S" fixes the seed).
template <class Testable>
void check_gtest(Testable&& testable, int cases) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = std::max(1, static_cast<int>(static_cast<long>(cases) * params.maxSuccess / 100));
  const auto result = rc::detail::checkTestable(std::forward<Testable>(testable), metadata, params);
  if (result.template is<rc::detail::SuccessResult>()) {
    const auto success = result.template get<rc::detail::SuccessResult>();
    if (!success.distribution.empty()) {
      rc::detail::printResultMessage(result, std::cout);
      std::cout << std::endl;
    }
  } else {
    std::ostringstream ss;
    rc::detail::printResultMessage(result, ss);
    FAIL() << ss.str() << std::endl;
  }
}

}  // namespace aerolpv::property

/// RC_GTEST_PROP(Suite, Name, ArgList) with `cases` successful cases.
#define AEROLPV_PROP(Suite, Name, cases, ArgList)                                     \
  void aerolpvProp_##Suite##_##Name ArgList;                                          \
  TEST(Suite, Name) { ::aerolpv::property::check_gtest(&aerolpvProp_##Suite##_##Name, cases); } \
  void aerolpvProp_##Suite##_##Name ArgList

namespace aerolpv::property {

/// A double uniform in [lo, hi] on a grid of 2^40 points, whatever the
/// test size (rapidcheck's inRange scales the range with the size, so the
/// first cases would all sit at lo); shrinks towards lo.
inline rc::Gen<double> uniform(double lo, double hi) {
  return rc::gen::resize(
      rc::kNominalSize,
      rc::gen::map(rc::gen::inRange<std::int64_t>(0, (std::int64_t{1} << 40) + 1), [lo, hi](std::int64_t k) {
        return lo + (hi - lo) * (static_cast<double>(k) / static_cast<double>(std::int64_t{1} << 40));
      }));
}

/// An integer uniform in [lo, hi), whatever the test size.
inline rc::Gen<int> uniform_int(int lo, int hi) { return rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo, hi)); }

/// A table value: mostly of a physical size, sometimes of a widely varying
/// magnitude (1e-20 .. 1e20, either sign) to exercise rounding.
inline rc::Gen<double> table_value() {
  return rc::gen::oneOf(uniform(-1.0, 1.0), uniform(-1e3, 1e3),
                        rc::gen::apply([](double m, int e) { return m * std::pow(10.0, e); },
                                       uniform(-1.0, 1.0), uniform_int(-20, 21)));
}

/// Strictly increasing breakpoints: n in [1, max_n], a start in [-100, 100]
/// and gaps in [1e-3, 50].
inline rc::Gen<std::vector<double>> breakpoints(int max_n) {
  return rc::gen::mapcat(uniform_int(1, max_n + 1), [](int n) {
    return rc::gen::apply(
        [](double start, std::vector<double> gaps) {
          std::vector<double> b{start};
          for (double g : gaps) b.push_back(b.back() + g);
          return b;
        },
        uniform(-100.0, 100.0), rc::gen::container<std::vector<double>>(static_cast<std::size_t>(n - 1), uniform(1e-3, 50.0)));
  });
}

}  // namespace aerolpv::property
