// tls_test_support.hpp — a self-signed certificate for 127.0.0.1 and localhost, made with OpenSSL
// when a test (or benchmark) needs a TLS server: nothing is checked in that could expire.
#pragma once

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace rlw::remote::test {

struct TestCertificate {
  std::string certificate_file;  ///< PEM; also the CA a client trusts
  std::string key_file;          ///< PEM
  bool ok = false;
};

/// Writes a fresh EC P-256 key and a self-signed certificate (CN localhost, SAN IP 127.0.0.1 and
/// DNS localhost, valid for a day) to `directory`.
inline TestCertificate makeTestCertificate(const std::filesystem::path& directory, const std::string& name = "server") {
  TestCertificate out;
  std::filesystem::create_directories(directory);
  out.certificate_file = (directory / (name + ".crt")).string();
  out.key_file = (directory / (name + ".key")).string();
  EVP_PKEY* key = EVP_EC_gen("P-256");
  X509* cert = X509_new();
  if (key == nullptr || cert == nullptr) return out;
  X509_set_version(cert, 2);
  ASN1_INTEGER_set(X509_get_serialNumber(cert), 1);
  X509_gmtime_adj(X509_getm_notBefore(cert), -3600);
  X509_gmtime_adj(X509_getm_notAfter(cert), 86400);
  X509_set_pubkey(cert, key);
  X509_NAME* subject = X509_get_subject_name(cert);
  X509_NAME_add_entry_by_txt(subject, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>("localhost"), -1, -1, 0);
  X509_set_issuer_name(cert, subject);
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, cert, cert, nullptr, nullptr, 0);
  X509_EXTENSION* san = X509V3_EXT_conf_nid(nullptr, &ctx, NID_subject_alt_name, "IP:127.0.0.1,DNS:localhost");
  X509_EXTENSION* basic = X509V3_EXT_conf_nid(nullptr, &ctx, NID_basic_constraints, "critical,CA:TRUE");
  if (san != nullptr) X509_add_ext(cert, san, -1);
  if (basic != nullptr) X509_add_ext(cert, basic, -1);
  X509_EXTENSION_free(san);
  X509_EXTENSION_free(basic);
  const bool signed_ok = X509_sign(cert, key, EVP_sha256()) > 0;
  FILE* c = std::fopen(out.certificate_file.c_str(), "wb");
  FILE* k = std::fopen(out.key_file.c_str(), "wb");
  const bool written = c != nullptr && k != nullptr && PEM_write_X509(c, cert) == 1 &&
                       PEM_write_PrivateKey(k, key, nullptr, nullptr, 0, nullptr, nullptr) == 1;
  if (c != nullptr) std::fclose(c);
  if (k != nullptr) std::fclose(k);
  X509_free(cert);
  EVP_PKEY_free(key);
  out.ok = signed_ok && written;
  return out;
}

}  // namespace rlw::remote::test
