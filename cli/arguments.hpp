// arguments.hpp — the typed option layer of the `rlw` commands: every option declares what it
// takes (a flag, a number with its range, unit and the reason for the range, a list, a pose, a
// name, a file to read or to write), and Arguments::parse checks the whole command line against
// those declarations before the command does any work: an unknown option, a value outside its
// range, an empty value, two options that conflict, the same file for two outputs — each is one
// usage error (exit 2) whose message names what is allowed. `--help` is generated from the same
// declarations. docs/cli.md, "Writing a command", shows how a command uses it.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rlw/core/input_limits.hpp"
#include "rlw/core/result.hpp"

namespace rlw::cli {

/// A closed, open or half-open interval of numbers, as the help and the messages print it:
/// "[0.01, 10] mm", "(0, 7] mm", "[0, 1)".
struct Range {
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  bool min_open = false;
  bool max_open = false;

  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]
  static constexpr Range aboveUpTo(double lo, double hi) { return {lo, hi, true, false}; }
  /// [lo, hi)
  static constexpr Range fromBelow(double lo, double hi) { return {lo, hi, false, true}; }

  constexpr bool contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  /// "[0.01, 10] mm"; `unit` may be empty.
  std::string describe(std::string_view unit) const;
};

enum class OptionType : unsigned char {
  kUntyped,     ///< `{name, takes_value, help}` as written before this layer; refused by the tests
  kFlag,        ///< no value
  kText,        ///< one word, e.g. a name checked by `check`
  kNumber,      ///< one finite number within `range`
  kInteger,     ///< a non-negative integer in [0, max_integer]
  kNumbers,     ///< min_count..max_count comma-separated numbers, each within `range`
  kPose,        ///< x,y,z,rx,ry,rz: mm within ±kMaxCoordinateMm, X-Y-Z Euler degrees within ±kMaxAngleDeg
  kJoints,      ///< q1..q6 in degrees, each within ±kMaxAngleDeg
  kNames,       ///< min_count..max_count comma-separated words, none empty, each checked by `check`
  kInputFile,   ///< a file to read: it must exist and not be a directory (checked before the run)
  kOutputFile,  ///< a file to write: not a directory, in a writable directory, no other output's
};

/// One option of a command. Build it with the named constructors and the modifiers:
///   OptionSpec::number("step-mm", "distance between measurements along the seam")
///       .within(Range::closed(0.01, 10.0), "mm", "finer than the sensor's 12.5 µm steps ...")
///       .byDefault("1")
/// (the first three members are those of the untyped `{name, takes_value, help}` form).
struct OptionSpec {
  std::string_view name{};  ///< without the leading "--"
  bool takes_value = false;
  std::string_view help{};
  OptionType type = OptionType::kUntyped;
  Range range{};             ///< kNumber, kNumbers: every value
  std::string_view unit{};   ///< kNumber, kNumbers: "mm", "Hz", "ms", "deg", or empty
  std::string_view why{};    ///< the reason for the range, from the physics
  std::string_view fallback{};  ///< the default as it would be written on the command line; empty: none
  std::size_t min_count = 1; ///< kNumbers, kNames
  std::size_t max_count = 1;
  std::uint64_t max_integer = std::numeric_limits<std::uint64_t>::max();  ///< kInteger
  /// kText, kNames: checks one name (an SDK parser such as standardSeamFromName); its error's
  /// message is the usage error, so it should list what is allowed.
  Status (*check)(std::string_view value) = nullptr;
  bool required = false;  ///< the command cannot run without it
  bool alone = false;     ///< takes no other option (e.g. --list)

  static constexpr OptionSpec flag(std::string_view name, std::string_view help) {
    return {name, false, help, OptionType::kFlag};
  }
  static constexpr OptionSpec text(std::string_view name, std::string_view help,
                                   Status (*check)(std::string_view) = nullptr) {
    OptionSpec o{name, true, help, OptionType::kText};
    o.check = check;
    return o;
  }
  static constexpr OptionSpec number(std::string_view name, std::string_view help) {
    return {name, true, help, OptionType::kNumber};
  }
  static constexpr OptionSpec numbers(std::string_view name, std::string_view help, std::size_t min_count,
                                      std::size_t max_count) {
    OptionSpec o{name, true, help, OptionType::kNumbers};
    o.min_count = min_count;
    o.max_count = max_count;
    return o;
  }
  /// A non-negative integer up to `max` (a port, a count).
  static constexpr OptionSpec integer(std::string_view name, std::string_view help, std::uint64_t max) {
    OptionSpec o{name, true, help, OptionType::kInteger};
    o.max_integer = max;
    return o;
  }
  /// A seed of the random generators: any 64-bit unsigned integer.
  static constexpr OptionSpec seed(std::string_view help) {
    OptionSpec o{"seed", true, help, OptionType::kInteger};
    o.fallback = "1";
    return o;
  }
  static constexpr OptionSpec pose(std::string_view name, std::string_view help) {
    OptionSpec o{name, true, help, OptionType::kPose};
    o.min_count = o.max_count = 6;
    return o;
  }
  static constexpr OptionSpec joints(std::string_view name, std::string_view help) {
    OptionSpec o{name, true, help, OptionType::kJoints};
    o.min_count = o.max_count = 6;
    return o;
  }
  static constexpr OptionSpec names(std::string_view name, std::string_view help, std::size_t max_count,
                                    Status (*check)(std::string_view) = nullptr) {
    OptionSpec o{name, true, help, OptionType::kNames};
    o.max_count = max_count;
    o.check = check;
    return o;
  }
  static constexpr OptionSpec inputFile(std::string_view name, std::string_view help) {
    return {name, true, help, OptionType::kInputFile};
  }
  static constexpr OptionSpec outputFile(std::string_view name, std::string_view help) {
    return {name, true, help, OptionType::kOutputFile};
  }

  /// The range of every value, its unit and why (for kNumber and kNumbers).
  constexpr OptionSpec within(Range r, std::string_view unit_name, std::string_view reason) const {
    OptionSpec o = *this;
    o.range = r;
    o.unit = unit_name;
    o.why = reason;
    return o;
  }
  constexpr OptionSpec byDefault(std::string_view value) const {
    OptionSpec o = *this;
    o.fallback = value;
    return o;
  }
  constexpr OptionSpec mandatory() const {
    OptionSpec o = *this;
    o.required = true;
    return o;
  }
  constexpr OptionSpec withNothingElse() const {
    OptionSpec o = *this;
    o.alone = true;
    return o;
  }

  /// The range as the help and the messages print it ("[0.01, 10] mm"), or empty for options
  /// without one. Poses and joints print their per-item ranges.
  std::string describeRange() const;
};

/// How two options of a command relate; checked by Arguments::parse (a usage error otherwise).
struct OptionRule {
  enum class Kind : unsigned char {
    kExactlyOne,  ///< exactly one of a and b
    kAtMostOne,   ///< not both
    kNeeds,       ///< a only with b
  };
  Kind kind;
  std::string_view a;
  std::string_view b;
};

/// A kText or kNames check made of an SDK parser `Result<T> parse(std::string_view)` whose error
/// lists the names allowed: `OptionSpec::text("seam", "...", checkWith<standardSeamFromName>)`.
template <auto Parse>
Status checkWith(std::string_view value) {
  const auto parsed = Parse(value);
  if (!parsed.ok()) return parsed.error();
  return {};
}

class Arguments {
 public:
  /// Parses `args` (after the command words) against the command's options and rules. "--help"
  /// and "-h" are always allowed. Fails with kInvalidArgument — a usage error — for an unknown
  /// option, a missing or empty value, an option given twice, a value that is not of its type or
  /// outside its range, a missing required option, options that conflict, or one output file
  /// given twice (or the same as an input); the message names the option and what is allowed.
  /// Defaults of options not given are filled in.
  static Result<Arguments> parse(std::span<const std::string_view> args, std::span<const OptionSpec> allowed,
                                 std::span<const OptionRule> rules = {});

  /// Checks the files before the command does any work: every input can be read and every output
  /// written (not a directory, its directory exists). kIo naming the option and the file.
  Status checkFiles() const;

  /// Whether the option was given on the command line (defaults do not count).
  bool has(std::string_view name) const { return given_.count(std::string(name)) != 0; }
  /// The text of the option as given, or its default; nullopt when neither.
  std::optional<std::string> value(std::string_view name) const;

  /// The value of a kNumber option (given or default); NaN when it has neither.
  double number(std::string_view name) const;
  /// The value of a kNumber option when given or defaulted.
  std::optional<double> optionalNumber(std::string_view name) const;
  /// The value of a kInteger option (given or default); 0 when it has neither.
  std::uint64_t integer(std::string_view name) const;
  /// The values of a kNumbers, kPose or kJoints option (given or default); empty when neither.
  std::vector<double> numbers(std::string_view name) const;
  /// The items of a kNames option (given or default); empty when neither.
  std::vector<std::string> names(std::string_view name) const;

  /// Before the typed layer: a number option, `fallback` when absent. Prefer number().
  Result<double> number(std::string_view name, double fallback) const;
  /// Before the typed layer: an unsigned option, `fallback` when absent. Prefer integer().
  Result<std::uint64_t> unsignedInteger(std::string_view name, std::uint64_t fallback) const;

  const OptionSpec* spec(std::string_view name) const;

 private:
  std::span<const OptionSpec> specs_;
  std::map<std::string, std::string, std::less<>> given_;
  std::map<std::string, std::string, std::less<>> values_;  ///< given or default
  std::map<std::string, std::vector<double>, std::less<>> numbers_;
  std::map<std::string, std::uint64_t, std::less<>> integers_;
};

/// Parses one value of an option as its type and range demand (the command line's value, or a
/// line of a batch on standard input). kInvalidArgument naming the option and what is allowed.
/// For kNumber, kNumbers, kPose and kJoints: the numbers; kInteger: one number (exact up to 2^53;
/// use parseInteger for more); others: nothing to parse (empty).
Result<std::vector<double>> parseValue(const OptionSpec& spec, std::string_view text);

/// Parses a kInteger option's value.
Result<std::uint64_t> parseInteger(const OptionSpec& spec, std::string_view text);

/// Before the typed layer: "1,2,3" → {1, 2, 3}; kInvalidArgument unless exactly `count` finite
/// numbers. Prefer parseValue with the option's spec, which also checks the range.
Result<std::vector<double>> parseNumberList(std::string_view text, std::size_t count, std::string_view what);

/// The usage text of a command: the synopsis, the description, and one entry per option with its
/// range, unit, default and why.
std::string usage(std::string_view synopsis, std::string_view description, std::span<const OptionSpec> options);

}  // namespace rlw::cli
