// conformance_verify_command.cpp — `rlw conformance verify FILE`: whether a JSON certificate is the
// one its run wrote, by its SHA-256 digest (rlw/conformance/certificate_verification.hpp;
// docs/conformance.md, "The certificate").
#include <string>

#include "command.hpp"
#include "json_writer.hpp"
#include "rlw/conformance/certificate_verification.hpp"
#include "rlw/core/input_limits.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw::cli {
namespace conformance_verify_command {

constexpr std::string_view kWords = "conformance verify";

constexpr OptionSpec kOptions[] = {
    OptionSpec::inputFile("certificate", "the JSON certificate to verify (also given bare: verify FILE)")
        .orBare()
        .mandatory(),
};

int run(const Arguments& args, Io& io) {
  const std::string path = *args.value("certificate");
  // A certificate is some kilobytes per check; a seam file's cap is far above any of them.
  const Result<std::string> text = readTextFile(path, kMaxSeamFileBytes, "certificate");
  if (!text.ok()) return reportError(io, kWords, text.error());
  const Result<conformance::VerifiedCertificate> verified = conformance::verifyCertificate(*text);
  if (!verified.ok()) {
    return reportError(io, kWords, Error::format(verified.error().kind(), "'{}': {}", path,
                                                 std::string(verified.error().message())));
  }
  JsonWriter w;
  w.beginObject();
  w.key("certificate").value(path);
  w.key("verified").value(true);
  w.key("schema").value(verified->schema);
  w.key("suite_version").value(verified->suite_version);
  w.key("verdict").value(verified->verdict);
  w.key("checks").value(static_cast<std::uint64_t>(verified->checks));
  // A partial certificate verifies as what it is: the checks selected, not the whole profiles.
  w.key("partial").value(!verified->selected_checks.empty());
  w.key("selected_checks").beginArray();
  for (const std::string& c : verified->selected_checks) w.value(c);
  w.endArray();
  w.key("digest_sha256").value(verified->digest_sha256);
  w.endObject();
  return printLine(io, w.str()) ? kExitOk : kExitFailed;
}

}  // namespace conformance_verify_command

const Command kConformanceVerifyCommand = {
    "conformance verify",
    "check that a conformance certificate is the one its run wrote (its SHA-256 digest)",
    "rlw conformance verify FILE",
    "Reads the JSON certificate FILE (as `rlw conformance` writes it), recomputes the SHA-256 digest\n"
    "of its canonical serialisation and compares it with the digest_sha256 it carries. Prints\n"
    "{\"certificate\",\"verified\":true,\"schema\",\"suite_version\",\"verdict\",\"checks\",\"partial\",\n"
    "\"selected_checks\",\"digest_sha256\"} and exits 0 when they match (partial true, with the checks\n"
    "selected, for a certificate of a run limited by --check: it certifies those checks only). Exit 1 when the file cannot be read, is not a certificate\n"
    "(parse) or was edited after it was written (invalid_argument, both digests named). The\n"
    "digest detects an edit; it is no signature: trust a certificate as far as where it came from.",
    conformance_verify_command::kOptions,
    conformance_verify_command::run};

}  // namespace rlw::cli
