// The few OpenSSL (libcrypto) operations a DDS Security set-up needs, behind RAII handles: EC P-256 keys,
// X.509 certificates signed by a CA, and S/MIME signing and verification of XML documents (what `openssl
// smime -sign -text` makes and what Cyclone's access-control plugin checks). Every failure throws
// std::runtime_error with what was being done and OpenSSL's reason.
#pragma once

#include <openssl/evp.h>
#include <openssl/x509.h>

#include <cstdint>
#include <memory>
#include <string>

namespace ildvs::tools::security {

struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct CertFree {
  void operator()(X509* c) const { X509_free(c); }
};
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Cert = std::unique_ptr<X509, CertFree>;

Key generate_p256_key();

struct CertRequest {
  std::string common_name;           // subject "CN=<common_name>"
  std::int64_t not_before_unix = 0;  // validity, seconds since the epoch
  std::int64_t not_after_unix = 0;
  std::uint64_t serial = 1;
  bool is_ca = false;
};
// Signed by `issuer_key`; the issuer is `issuer` (nullptr: self-signed with the request's own name).
Cert make_certificate(const CertRequest& request, EVP_PKEY* subject_key, const X509* issuer,
                      EVP_PKEY* issuer_key);

std::string to_pem(const X509* cert);
std::string to_pem(EVP_PKEY* private_key);
Cert certificate_from_pem(const std::string& pem, const std::string& what);
Key private_key_from_pem(const std::string& pem, const std::string& what);

// "CN=controld" (RFC 2253 order, as in the permissions documents' subject_name).
std::string subject_name(const X509* cert);

// S/MIME, detached, text (the `openssl smime -sign -text` form), signed by `signer` with `key`.
std::string smime_sign(const std::string& text, const X509* signer, EVP_PKEY* key);

struct SmimeCheck {
  enum class Result { valid, not_smime, bad_signature, untrusted_signer } result;
  std::string content;  // the signed text (when the signature itself checks out)
  std::string reason;   // OpenSSL's reason when not valid
};
// Checks the signature over the content and that the signer chains to `ca`.
SmimeCheck smime_verify(const std::string& smime, const X509* ca);

// "" while `cert` is valid now; else "expired on <date>" or "not valid before <date>".
std::string validity_problem(const X509* cert);
// The certificate's signature checks out with the CA's public key (and names the CA as its issuer).
bool issued_by(const X509* cert, const X509* ca);
// "CN=..." of the certificate's issuer.
std::string issuer_name(const X509* cert);
bool key_matches(const X509* cert, EVP_PKEY* key);

// The text of the last OpenSSL errors (and clears them), for messages.
std::string openssl_errors();

}  // namespace ildvs::tools::security
