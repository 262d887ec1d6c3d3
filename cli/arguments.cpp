// arguments.cpp — the typed option layer of the `rlw` commands (arguments.hpp).
#include "arguments.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "rlw/core/printable_text.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw::cli {
namespace {

constexpr Range kCoordinateRange = Range::closed(-kMaxCoordinateMm, kMaxCoordinateMm);
constexpr Range kAngleRange = Range::closed(-kMaxAngleDeg, kMaxAngleDeg);
constexpr std::string_view kCoordinateWhy =
    "about seven times the reach of the largest robot (the RX130's 1.4 m); further is a unit error";
constexpr std::string_view kAngleWhy = "two turns; the joints turn at most ±270° (joint 6)";

std::string allowedList(std::span<const OptionSpec> allowed) {
  std::string out;
  for (const OptionSpec& o : allowed) {
    if (!out.empty()) out += ", ";
    out += "--";
    out += o.name;
  }
  return out.empty() ? "none" : out;
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

std::string quoted(std::string_view text) { return "'" + printableText(text) + "'"; }

Result<double> toNumber(std::string_view text, std::string_view what) {
  text = trimmed(text);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: {} is not a finite number", what, quoted(text));
  }
  return v;
}

std::vector<std::string_view> splitCommas(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string_view::npos ? text.size() - start : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view metavar(const OptionSpec& o) {
  switch (o.type) {
    case OptionType::kUntyped: return o.takes_value ? "VALUE" : "";
    case OptionType::kFlag: return "";
    case OptionType::kText: return "NAME";
    case OptionType::kNumber: return "X";
    case OptionType::kInteger: return "N";
    case OptionType::kNumbers: return o.max_count > 1 ? "X,..." : "X";
    case OptionType::kPose: return "x,y,z,rx,ry,rz";
    case OptionType::kJoints: return "q1,...,q6";
    case OptionType::kNames: return o.max_count > 1 ? "NAME[,...]" : "NAME";
    case OptionType::kInputFile:
    case OptionType::kOutputFile: return "FILE";
  }
  return "VALUE";
}

// The range and unit of item k of a list option.
struct ItemRange {
  Range range;
  std::string_view unit;
  std::string_view why;
};

ItemRange itemRange(const OptionSpec& spec, std::size_t k) {
  if (spec.type == OptionType::kPose) {
    return k < 3 ? ItemRange{kCoordinateRange, "mm", kCoordinateWhy} : ItemRange{kAngleRange, "deg", kAngleWhy};
  }
  if (spec.type == OptionType::kJoints) return {kAngleRange, "deg", kAngleWhy};
  return {spec.range, spec.unit, spec.why};
}

Status checkRange(const OptionSpec& spec, const ItemRange& r, double v, std::string_view text, std::string_view item) {
  if (r.range.contains(v)) return {};
  return Error::format(ErrorKind::kInvalidArgument, "--{} {}{} is outside {}{}{}", spec.name, quoted(trimmed(text)),
                       item, r.range.describe(r.unit), r.why.empty() ? "" : ": ", r.why);
}

}  // namespace

std::string Range::describe(std::string_view unit) const {
  return fmt::format("{}{:g}, {:g}{}{}{}", min_open ? '(' : '[', min, max, max_open ? ')' : ']',
                     unit.empty() ? "" : " ", unit);
}

std::string OptionSpec::describeRange() const {
  switch (type) {
    case OptionType::kNumber: return range.describe(unit);
    case OptionType::kNumbers: return "each in " + range.describe(unit);
    case OptionType::kPose:
      return fmt::format("x,y,z in {}, rx,ry,rz (X-Y-Z Euler) in {}", kCoordinateRange.describe("mm"),
                         kAngleRange.describe("deg"));
    case OptionType::kJoints: return "each in " + kAngleRange.describe("deg");
    case OptionType::kInteger: return fmt::format("an integer in [0, {}]", max_integer);
    default: return {};
  }
}

Result<std::vector<double>> parseValue(const OptionSpec& spec, std::string_view text) {
  const std::string what = fmt::format("--{}", spec.name);
  switch (spec.type) {
    case OptionType::kNumber: {
      const Result<double> v = toNumber(text, what);
      if (!v.ok()) return v.error();
      if (const Status in = checkRange(spec, itemRange(spec, 0), *v, text, ""); !in) return in.error();
      return std::vector<double>{*v};
    }
    case OptionType::kNumbers:
    case OptionType::kPose:
    case OptionType::kJoints: {
      const std::vector<std::string_view> items = splitCommas(text);
      if (items.size() < spec.min_count || items.size() > spec.max_count) {
        const std::string count = spec.min_count == spec.max_count
                                      ? fmt::format("exactly {}", spec.min_count)
                                      : fmt::format("{} to {}", spec.min_count, spec.max_count);
        return Error::format(ErrorKind::kInvalidArgument, "{}: got {} numbers in {}; give {}, comma-separated", what,
                             items.size(), quoted(text.substr(0, 80)), count);
      }
      std::vector<double> out;
      out.reserve(items.size());
      for (std::size_t k = 0; k < items.size(); ++k) {
        const Result<double> v = toNumber(items[k], what);
        if (!v.ok()) return v.error();
        const std::string item = items.size() > 1 ? fmt::format(" (value {})", k + 1) : std::string();
        if (const Status in = checkRange(spec, itemRange(spec, k), *v, items[k], item); !in) return in.error();
        out.push_back(*v);
      }
      return out;
    }
    case OptionType::kInteger: {
      const Result<std::uint64_t> n = parseInteger(spec, text);
      if (!n.ok()) return n.error();
      return std::vector<double>{static_cast<double>(*n)};
    }
    default: return std::vector<double>{};
  }
}

Result<std::uint64_t> parseInteger(const OptionSpec& spec, std::string_view text) {
  const std::string_view t = trimmed(text);
  std::uint64_t n = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
  if (ec != std::errc() || ptr != t.data() + t.size() || t.empty() || n > spec.max_integer) {
    return Error::format(ErrorKind::kInvalidArgument, "--{}: {} is not an integer in [0, {}]", spec.name, quoted(t),
                         spec.max_integer);
  }
  return n;
}

Result<Arguments> Arguments::parse(std::span<const std::string_view> args, std::span<const OptionSpec> allowed,
                                   std::span<const OptionRule> rules) {
  Arguments out;
  out.specs_ = allowed;
  if (std::any_of(args.begin(), args.end(), [](std::string_view a) { return a == "--help" || a == "-h"; })) {
    out.given_["help"] = "";
    return out;
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a.substr(0, 2) != "--") {
      return Error::format(ErrorKind::kInvalidArgument, "unexpected argument {}; options are {}", quoted(a),
                           allowedList(allowed));
    }
    std::string_view name = a.substr(2);
    const OptionSpec* found = nullptr;
    for (const OptionSpec& o : allowed) found = o.name == name ? &o : found;
    if (found == nullptr) {
      const std::size_t equals = name.find('=');
      if (equals != std::string_view::npos) {
        return Error::format(ErrorKind::kInvalidArgument, "write {} as '--{} {}' (a space, not '=')", quoted(a),
                             printableText(name.substr(0, equals)), printableText(name.substr(equals + 1)));
      }
      return Error::format(ErrorKind::kInvalidArgument, "unknown option {}; options are {}", quoted(a),
                           allowedList(allowed));
    }
    const OptionSpec& spec = *found;
    if (out.has(name)) return Error::format(ErrorKind::kInvalidArgument, "option '--{}' given twice", name);
    if (!spec.takes_value) {
      out.given_[std::string(name)] = "";
      out.values_[std::string(name)] = "";
      continue;
    }
    if (i + 1 >= args.size() || args[i + 1].substr(0, 2) == "--") {
      return Error::format(ErrorKind::kInvalidArgument, "option '--{}' needs a value: {}", name, spec.help);
    }
    const std::string_view text = args[++i];
    if (trimmed(text).empty()) {
      return Error::format(ErrorKind::kInvalidArgument, "option '--{}' has an empty value; give {}", name, spec.help);
    }
    out.given_[std::string(name)] = std::string(text);
    out.values_[std::string(name)] = std::string(text);
  }
  // Defaults of the options not given, through the same parser as given values.
  for (const OptionSpec& o : allowed) {
    if (!o.fallback.empty() && !out.has(o.name)) out.values_[std::string(o.name)] = std::string(o.fallback);
  }
  for (const OptionSpec& o : allowed) {
    const auto it = out.values_.find(o.name);
    if (it == out.values_.end()) {
      if (o.required) {
        return Error::format(ErrorKind::kInvalidArgument, "option '--{}' is required: {}", o.name, o.help);
      }
      continue;
    }
    const std::string& text = it->second;
    switch (o.type) {
      case OptionType::kNumber:
      case OptionType::kNumbers:
      case OptionType::kPose:
      case OptionType::kJoints: {
        Result<std::vector<double>> v = parseValue(o, text);
        if (!v.ok()) return v.error();
        out.numbers_[std::string(o.name)] = std::move(*v);
        break;
      }
      case OptionType::kInteger: {
        const Result<std::uint64_t> n = parseInteger(o, text);
        if (!n.ok()) return n.error();
        out.integers_[std::string(o.name)] = *n;
        break;
      }
      case OptionType::kText:
        if (o.check != nullptr) {
          if (const Status valid = o.check(trimmed(text)); !valid) {
            return Error::format(valid.error().kind(), "--{}: {}", o.name, valid.error().message());
          }
        }
        break;
      case OptionType::kNames: {
        const std::vector<std::string_view> items = splitCommas(text);
        if (items.size() > o.max_count) {
          return Error::format(ErrorKind::kInvalidArgument, "--{}: {} names; give at most {}", o.name, items.size(),
                               o.max_count);
        }
        for (std::size_t k = 0; k < items.size(); ++k) {
          const std::string_view item = trimmed(items[k]);
          if (item.empty()) {
            return Error::format(ErrorKind::kInvalidArgument, "--{}: name {} of {} is empty; give {}", o.name, k + 1,
                                 quoted(text), o.help);
          }
          for (std::size_t j = 0; j < k; ++j) {
            if (trimmed(items[j]) == item) {
              return Error::format(ErrorKind::kInvalidArgument, "--{}: {} is named twice", o.name, quoted(item));
            }
          }
          if (o.check != nullptr) {
            if (const Status valid = o.check(item); !valid) {
              return Error::format(valid.error().kind(), "--{}: {}", o.name, valid.error().message());
            }
          }
        }
        break;
      }
      default: break;
    }
  }
  // An option that takes no other.
  for (const OptionSpec& o : allowed) {
    if (!o.alone || !out.has(o.name)) continue;
    for (const auto& [other, text] : out.given_) {
      if (other != o.name) {
        return Error::format(ErrorKind::kInvalidArgument, "--{} takes no other option; drop --{}", o.name, other);
      }
    }
  }
  for (const OptionRule& r : rules) {
    const bool a = out.has(r.a);
    const bool b = out.has(r.b);
    switch (r.kind) {
      case OptionRule::Kind::kExactlyOne:
        if (a == b) {
          return Error::format(ErrorKind::kInvalidArgument, "give exactly one of --{} and --{}{}", r.a, r.b,
                               a ? ", not both" : "");
        }
        break;
      case OptionRule::Kind::kAtMostOne:
        if (a && b) return Error::format(ErrorKind::kInvalidArgument, "--{} and --{} conflict; give one", r.a, r.b);
        break;
      case OptionRule::Kind::kNeeds:
        if (a && !b) return Error::format(ErrorKind::kInvalidArgument, "--{} needs --{}", r.a, r.b);
        break;
    }
  }
  // No file written twice, nor over a file read. Special files (/dev/null, a terminal) may be.
  std::vector<const OptionSpec*> files;
  for (const OptionSpec& o : allowed) {
    if ((o.type == OptionType::kOutputFile || o.type == OptionType::kInputFile) && out.has(o.name)) files.push_back(&o);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    for (std::size_t j = i + 1; j < files.size(); ++j) {
      if (files[i]->type != OptionType::kOutputFile && files[j]->type != OptionType::kOutputFile) continue;
      const std::string& a = out.given_.find(files[i]->name)->second;
      const std::string& b = out.given_.find(files[j]->name)->second;
      if (sameFile(a, b) && !isSpecialFile(a)) {
        return Error::format(ErrorKind::kInvalidArgument, "--{} and --{} name the same file {}; give each its own",
                             files[i]->name, files[j]->name, quoted(a));
      }
    }
  }
  return out;
}

Status Arguments::checkFiles() const {
  for (const OptionSpec& o : specs_) {
    const auto it = given_.find(o.name);
    if (it == given_.end()) continue;
    const std::string what = fmt::format("--{}", o.name);
    if (o.type == OptionType::kInputFile) {
      if (const Status s = checkReadable(it->second, what); !s) return s;
    } else if (o.type == OptionType::kOutputFile) {
      if (const Status s = checkWritable(it->second, what); !s) return s;
    }
  }
  return {};
}

const OptionSpec* Arguments::spec(std::string_view name) const {
  for (const OptionSpec& o : specs_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::optional<std::string> Arguments::value(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

double Arguments::number(std::string_view name) const {
  const std::optional<double> v = optionalNumber(name);
  return v ? *v : std::nan("");
}

std::optional<double> Arguments::optionalNumber(std::string_view name) const {
  const auto it = numbers_.find(name);
  if (it == numbers_.end() || it->second.empty()) return std::nullopt;
  return it->second.front();
}

std::uint64_t Arguments::integer(std::string_view name) const {
  const auto it = integers_.find(name);
  return it == integers_.end() ? 0 : it->second;
}

std::vector<double> Arguments::numbers(std::string_view name) const {
  const auto it = numbers_.find(name);
  return it == numbers_.end() ? std::vector<double>{} : it->second;
}

std::vector<std::string> Arguments::names(std::string_view name) const {
  std::vector<std::string> out;
  const auto v = value(name);
  if (!v) return out;
  for (const std::string_view item : splitCommas(*v)) out.emplace_back(trimmed(item));
  return out;
}

Result<double> Arguments::number(std::string_view name, double fallback) const {
  if (const std::optional<double> v = optionalNumber(name)) return *v;
  const auto v = value(name);
  if (!v) return fallback;
  return toNumber(*v, fmt::format("--{}", name));
}

Result<std::uint64_t> Arguments::unsignedInteger(std::string_view name, std::uint64_t fallback) const {
  if (const auto it = integers_.find(name); it != integers_.end()) return it->second;
  const auto v = value(name);
  if (!v) return fallback;
  OptionSpec untyped{name, true, ""};
  return parseInteger(untyped, *v);
}

Result<std::vector<double>> parseNumberList(std::string_view text, std::size_t count, std::string_view what) {
  std::vector<double> out;
  for (const std::string_view item : splitCommas(text)) {
    const Result<double> v = toNumber(item, what);
    if (!v.ok()) return v.error();
    out.push_back(*v);
  }
  if (out.size() != count) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: got {} numbers in {}; give exactly {}, comma-separated",
                         what, out.size(), quoted(text), count);
  }
  return out;
}

std::string usage(std::string_view synopsis, std::string_view description, std::span<const OptionSpec> options) {
  std::string out = fmt::format("usage: {}\n\n{}\n", synopsis, description);
  if (!options.empty()) {
    out += "\noptions:\n";
    for (const OptionSpec& o : options) {
      const std::string head = fmt::format("--{} {}", o.name, metavar(o));
      out += fmt::format("  {:<26} {}{}\n", head, o.help, o.required ? " (required)" : "");
      std::string detail = o.describeRange();
      if (!o.fallback.empty()) detail += fmt::format("{}default {}", detail.empty() ? "" : ", ", o.fallback);
      if (!o.why.empty()) detail += fmt::format(": {}", o.why);
      if (o.alone) detail += detail.empty() ? "takes no other option" : "; takes no other option";
      // The detail wrapped at about 100 columns, under the help.
      std::string_view rest = detail;
      while (!rest.empty()) {
        constexpr std::size_t kWidth = 70;
        std::size_t cut = rest.size();
        if (cut > kWidth) {
          const std::size_t space = rest.rfind(' ', kWidth);
          cut = space == std::string_view::npos || space == 0 ? kWidth : space;
        }
        out += fmt::format("  {:<26} {}\n", "", rest.substr(0, cut));
        rest.remove_prefix(cut);
        while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
      }
    }
  }
  out += fmt::format("  {:<26} this text\n", "-h, --help");
  return out;
}

}  // namespace rlw::cli
