// certificate_digest.cpp — SHA-256 over the canonical certificate (certificate_digest.hpp), through
// OpenSSL's EVP interface.
#include "certificate_digest.hpp"

#include <openssl/evp.h>

#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

namespace rlw::conformance {

std::string certificateDigest(const proto::Certificate& certificate) {
  proto::Certificate canonical = certificate;
  canonical.clear_digest_sha256();
  // JSON has one NaN: a NaN of another sign or payload reads back as the quiet one.
  for (proto::Check& check : *canonical.mutable_checks()) {
    for (proto::Figure& figure : *check.mutable_figures()) {
      if (std::isnan(figure.value())) figure.set_value(std::numeric_limits<double>::quiet_NaN());
      if (figure.has_threshold() && std::isnan(figure.threshold())) {
        figure.set_threshold(std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    canonical.SerializeToCodedStream(&coded);
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1) return {};
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

}  // namespace rlw::conformance
