#include "pki.hpp"

#include <openssl/bio.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509v3.h>

#include <stdexcept>

namespace ildvs::tools::security {
namespace {

struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
using Bio = std::unique_ptr<BIO, BioFree>;

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + openssl_errors());
}

Bio memory_bio() {
  Bio b(BIO_new(BIO_s_mem()));
  if (!b) fail("BIO_new");
  return b;
}

Bio read_bio(const std::string& bytes) {
  Bio b(BIO_new_mem_buf(bytes.data(), static_cast<int>(bytes.size())));
  if (!b) fail("BIO_new_mem_buf");
  return b;
}

std::string contents(BIO* b) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(b, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

void add_extension(X509* cert, const X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, const_cast<X509*>(issuer), cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || !X509_add_ext(cert, ext, -1)) fail(std::string("adding the certificate extension ") + value);
  X509_EXTENSION_free(ext);
}

}  // namespace

std::string openssl_errors() {
  std::string text;
  while (const unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    text += (text.empty() ? "" : "; ") + std::string(buf);
  }
  return text.empty() ? "no OpenSSL error recorded" : text;
}

Key generate_p256_key() {
  Key k(EVP_EC_gen("P-256"));
  if (!k) fail("generating an EC P-256 key");
  return k;
}

Cert make_certificate(const CertRequest& request, EVP_PKEY* subject_key, const X509* issuer,
                      EVP_PKEY* issuer_key) {
  Cert cert(X509_new());
  if (!cert) fail("X509_new");
  X509_set_version(cert.get(), 2);  // v3
  ASN1_INTEGER_set_uint64(X509_get_serialNumber(cert.get()), request.serial);
  if (!ASN1_TIME_set(X509_getm_notBefore(cert.get()), static_cast<time_t>(request.not_before_unix)) ||
      !ASN1_TIME_set(X509_getm_notAfter(cert.get()), static_cast<time_t>(request.not_after_unix)))
    fail("setting the certificate's validity");
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(request.common_name.c_str()), -1, -1, 0);
  X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : name);
  X509_set_pubkey(cert.get(), subject_key);
  const X509* issuer_cert = issuer ? issuer : cert.get();
  if (request.is_ca) {
    add_extension(cert.get(), issuer_cert, NID_basic_constraints, "critical,CA:TRUE");
    add_extension(cert.get(), issuer_cert, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    add_extension(cert.get(), issuer_cert, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(cert.get(), issuer_cert, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  add_extension(cert.get(), issuer_cert, NID_subject_key_identifier, "hash");
  if (!X509_sign(cert.get(), issuer_key, EVP_sha256()))
    fail("signing the certificate of " + request.common_name);
  return cert;
}

std::string to_pem(const X509* cert) {
  Bio b = memory_bio();
  if (!PEM_write_bio_X509(b.get(), const_cast<X509*>(cert))) fail("PEM_write_bio_X509");
  return contents(b.get());
}

std::string to_pem(EVP_PKEY* private_key) {
  Bio b = memory_bio();
  if (!PEM_write_bio_PrivateKey(b.get(), private_key, nullptr, nullptr, 0, nullptr, nullptr))
    fail("PEM_write_bio_PrivateKey");
  return contents(b.get());
}

Cert certificate_from_pem(const std::string& pem, const std::string& what) {
  Bio b = read_bio(pem);
  Cert c(PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr));
  if (!c) fail(what + ": not a PEM certificate");
  return c;
}

Key private_key_from_pem(const std::string& pem, const std::string& what) {
  Bio b = read_bio(pem);
  Key k(PEM_read_bio_PrivateKey(b.get(), nullptr, nullptr, nullptr));
  if (!k) fail(what + ": not a PEM private key (or one with a password)");
  return k;
}

namespace {

std::string time_text(const ASN1_TIME* t) {
  Bio b = memory_bio();
  ASN1_TIME_print(b.get(), t);
  return contents(b.get());
}

std::string name_text(const X509_NAME* name) {
  Bio b = memory_bio();
  X509_NAME_print_ex(b.get(), name, 0, XN_FLAG_RFC2253);
  return contents(b.get());
}

}  // namespace

std::string validity_problem(const X509* cert) {
  const ASN1_TIME* not_before = X509_get0_notBefore(cert);
  const ASN1_TIME* not_after = X509_get0_notAfter(cert);
  if (X509_cmp_current_time(not_before) > 0) return "not valid before " + time_text(not_before);
  if (X509_cmp_current_time(not_after) < 0) return "expired on " + time_text(not_after);
  return "";
}

bool issued_by(const X509* cert, const X509* ca) {
  if (X509_check_issued(const_cast<X509*>(ca), const_cast<X509*>(cert)) != X509_V_OK) return false;
  const bool ok = X509_verify(const_cast<X509*>(cert), X509_get0_pubkey(ca)) == 1;
  ERR_clear_error();
  return ok;
}

std::string issuer_name(const X509* cert) {
  return name_text(X509_get_issuer_name(cert));
}

std::string subject_name(const X509* cert) {
  return name_text(X509_get_subject_name(cert));
}

bool key_matches(const X509* cert, EVP_PKEY* key) {
  const bool ok = X509_check_private_key(cert, key) == 1;
  ERR_clear_error();
  return ok;
}

std::string smime_sign(const std::string& text, const X509* signer, EVP_PKEY* key) {
  constexpr int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio in = read_bio(text);
  std::unique_ptr<PKCS7, Pkcs7Free> p7(PKCS7_sign(const_cast<X509*>(signer), key, nullptr, in.get(), flags));
  if (!p7) fail("PKCS7_sign");
  Bio out = memory_bio();
  if (!SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags)) fail("SMIME_write_PKCS7");
  return contents(out.get());
}

SmimeCheck smime_verify(const std::string& smime, const X509* ca) {
  Bio in = read_bio(smime);
  BIO* detached = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(in.get(), &detached));
  Bio content(detached);
  if (!p7 || !content) return {SmimeCheck::Result::not_smime, "", openssl_errors()};
  const std::string signed_part = [&] {
    // Read the detached part once, then check it twice (signature alone, then with the CA).
    std::string bytes;
    char buf[4096];
    int n;
    while ((n = BIO_read(content.get(), buf, sizeof buf)) > 0)
      bytes.append(buf, static_cast<std::size_t>(n));
    return bytes;
  }();
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), const_cast<X509*>(ca));
  const auto verify = [&](int flags) {
    Bio data = read_bio(signed_part);
    Bio out = memory_bio();
    const int ok = PKCS7_verify(p7.get(), nullptr, store.get(), data.get(), out.get(), flags | PKCS7_TEXT);
    return std::make_pair(ok == 1, contents(out.get()));
  };
  const auto [signature_ok, text] = verify(PKCS7_NOVERIFY);
  if (!signature_ok) return {SmimeCheck::Result::bad_signature, "", openssl_errors()};
  if (!verify(0).first) return {SmimeCheck::Result::untrusted_signer, text, openssl_errors()};
  return {SmimeCheck::Result::valid, text, ""};
}

}  // namespace ildvs::tools::security
