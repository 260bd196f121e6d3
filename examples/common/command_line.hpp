// Command-line reading shared by the example programs: options given as `--name value` or
// `--name=value`, and numbers that must be whole, finite numbers. Bad input throws
// ephyra::InvalidParameter naming the option and the text.
#pragma once

#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <string_view>

#include "ephyra/errors.hpp"

namespace ephyra::examples {

/// \brief The number `text` given for `option`; throws unless all of it is one finite number.
inline double parse_number(std::string_view option, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw InvalidParameter(std::string(option) + " = '" + text + "': must be a number");
  return value;
}

/// \brief The whole number `text` given for `option`, in [low, high] (by default any int);
/// throws otherwise.
inline int parse_integer(std::string_view option, const std::string& text, int low = std::numeric_limits<int>::min(),
                         int high = std::numeric_limits<int>::max()) {
  const double value = parse_number(option, text);
  if (value != std::floor(value) || value < low || value > high) {
    const bool bounded = low != std::numeric_limits<int>::min() || high != std::numeric_limits<int>::max();
    throw InvalidParameter(std::string(option) + " = '" + text + "': must be an integer" +
                           (bounded ? " in [" + std::to_string(low) + ", " + std::to_string(high) + "]" : ""));
  }
  return static_cast<int>(value);
}

/// \brief Walks argv: argument() is the argument as typed (compare flags with it), name() the
/// option up to a '=', value() the text after the '=' or else the next argument.
class OptionReader {
 public:
  OptionReader(int argc, char** argv) : m_argc(argc), m_argv(argv) {}

  /// \brief Moves to the next argument; false when there is none.
  bool next() {
    if (++m_index >= m_argc) return false;
    m_argument = m_argv[m_index];
    const auto eq = m_argument.find('=');
    m_has_value = eq != std::string::npos;
    m_name = m_has_value ? m_argument.substr(0, eq) : m_argument;
    m_value = m_has_value ? m_argument.substr(eq + 1) : std::string();
    return true;
  }
  [[nodiscard]] const std::string& argument() const { return m_argument; }
  [[nodiscard]] const std::string& name() const { return m_name; }
  /// \brief The option's value; throws when the command line ends without one.
  const std::string& value() {
    if (!m_has_value) {
      if (m_index + 1 >= m_argc) throw InvalidParameter(m_name + ": missing value (see --help)");
      m_value = m_argv[++m_index];
      m_has_value = true;
    }
    return m_value;
  }
  /// \brief The option's value as a number (parse_number).
  double number() { return parse_number(m_name, value()); }
  /// \brief The option's value as a whole number in [low, high] (parse_integer).
  int integer(int low = std::numeric_limits<int>::min(), int high = std::numeric_limits<int>::max()) {
    return parse_integer(m_name, value(), low, high);
  }

 private:
  int m_argc;
  char** m_argv;
  int m_index = 0;
  std::string m_argument, m_name, m_value;
  bool m_has_value = false;
};

}  // namespace ephyra::examples
