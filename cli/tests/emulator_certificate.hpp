// emulator_certificate.hpp — the one in-process conformance run of the tool's tests: every
// profile against the emulator, `rlw conformance --robot emulator --sensor emulator --json F
// --junit F --html F`, made the first time a test of this process asks for it and kept for the
// others. Conformance.* read its certificate, summary, JUnit XML and HTML report; Serve.* compare a
// served cell's figures with it. ctest runs those tests in one process of their own
// (cli/tests/CMakeLists.txt, rlw_tool_conformance_tests), so that the suites run once in process per
// build; a test that lands in another process still gets a whole run, made there.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

#include "run_rlw.hpp"

namespace rlw::cli::test {

struct EmulatorCertificate {
  Outcome outcome;  ///< exit code, standard output (empty: the certificate went to the file), the summary
  std::string json;  ///< the certificate file's text
  std::string junit;
  std::string html;
  google::protobuf::Struct certificate;
};

inline const EmulatorCertificate& emulatorCertificate() {
  static const EmulatorCertificate run = [] {
    EmulatorCertificate r;
    const std::string stem = testing::TempDir() + "rlw_emulator_certificate_" + std::to_string(::getpid());
    const std::string json = stem + ".json";
    const std::string junit = stem + ".xml";
    const std::string html = stem + ".html";
    r.outcome = runRlw({"conformance", "--robot", "emulator", "--sensor", "emulator", "--json", json,
                        "--junit", junit, "--html", html});
    r.json = readFile(json);
    r.junit = readFile(junit);
    r.html = readFile(html);
    for (const std::string& path : {json, junit, html}) std::remove(path.c_str());
    if (!r.json.empty()) r.certificate = parseJson(r.json);
    return r;
  }();
  return run;
}

/// The checks of a certificate of one profile.
inline std::vector<google::protobuf::Struct> checksOfProfile(const google::protobuf::Struct& certificate,
                                                              const std::string& profile) {
  std::vector<google::protobuf::Struct> out;
  for (const auto& c : certificate.fields().at("checks").list_value().values()) {
    if (c.struct_value().fields().at("profile").string_value() == profile) out.push_back(c.struct_value());
  }
  return out;
}

}  // namespace rlw::cli::test
