// run_rlw.hpp — runs the `rlw` tool in-process and parses its JSON output through protobuf's
// JSON mapping (google.protobuf.Struct), for the tool's tests.
#pragma once

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "command.hpp"

namespace rlw::cli::test {

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

/// Runs `rlw args` in-process with `input` on standard input; standard output goes to `out_buffer`
/// when given (a failing one stands for a full disk) and is then not captured.
inline Outcome runRlw(const std::vector<std::string>& args, const std::string& input = "",
                      std::streambuf* out_buffer = nullptr) {
  std::istringstream in(input);
  std::ostringstream captured;
  std::ostream redirected(out_buffer);
  std::ostringstream err;
  Io io{in, out_buffer != nullptr ? redirected : captured, err};
  std::vector<const char*> argv = {"rlw"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  Outcome o;
  o.code = run(static_cast<int>(argv.size()), argv.data(), io);
  o.out = captured.str();
  o.err = err.str();
  return o;
}

/// One JSON object (one line of output) as a protobuf Struct.
inline google::protobuf::Struct parseJson(const std::string& line) {
  google::protobuf::Struct s;
  const auto status = google::protobuf::util::JsonStringToMessage(line, &s);
  EXPECT_TRUE(status.ok()) << status.message() << " in: " << line;
  return s;
}

/// The lines of a multi-line output.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline double number(const google::protobuf::Value& v) { return v.number_value(); }

/// A number field of a JSON object; a missing field fails the test and gives NaN.
inline double field(const google::protobuf::Struct& json, const std::string& key) {
  EXPECT_TRUE(json.fields().contains(key)) << key;
  return json.fields().contains(key) ? json.fields().at(key).number_value() : std::nan("");
}

/// A whole file as a string; empty when it cannot be read.
inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<double> numbers(const google::protobuf::Value& v) {
  std::vector<double> out;
  for (const auto& x : v.list_value().values()) out.push_back(x.number_value());
  return out;
}

}  // namespace rlw::cli::test
