// finite_number.h — a CLI11 check that a number given on the command line is
// finite. CLI11's own PositiveNumber, NonNegativeNumber and Range compare
// with < and >, which NaN passes, and take "inf" and 1e999 as numbers.
#pragma once

#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

namespace vkray::app {

/// Fails "VALUE is not a finite number" for nan, inf and what overflows a
/// double (1e999); use it with & before CLI11's range checks.
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
          return text + " is not a finite number";
        return {};
      },
      "", "FINITE");
}

/// Fails unless a finite number above 0 ("inf is not a finite number above 0").
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value > 0))
          return text + " is not a finite number above 0";
        return {};
      },
      "", "POSITIVE");
}

/// Fails unless a finite number of at least 0 ("-1 is not a finite number of
/// 0 or more").
inline CLI::Validator non_negative_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < 0)
          return text + " is not a finite number of 0 or more";
        return {};
      },
      "", "NON_NEGATIVE");
}

} // namespace vkray::app
