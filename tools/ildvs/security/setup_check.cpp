#include "setup_check.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "documents.hpp"
#include "pki.hpp"

namespace ildvs::tools::security {
namespace {

class Checker {
 public:
  std::vector<std::string> problems;

  void problem(const std::string& path, const std::string& what) { problems.push_back(path + ": " + what); }

  std::optional<std::string> read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      problem(path, "missing or unreadable");
      return std::nullopt;
    }
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  Cert certificate(const std::string& path) {
    const auto pem = read(path);
    if (!pem) return nullptr;
    try {
      Cert c = certificate_from_pem(*pem, path);
      if (const std::string v = validity_problem(c.get()); !v.empty()) problem(path, "certificate " + v);
      return c;
    } catch (const std::exception&) {
      problem(path, "not a PEM certificate");
      return nullptr;
    }
  }

  // The signed text of an S/MIME document, when its signature is good and by the CA.
  std::optional<std::string> signed_document(const std::string& path, const X509* ca) {
    const auto smime = read(path);
    if (!smime) return std::nullopt;
    const SmimeCheck c = smime_verify(*smime, ca);
    switch (c.result) {
      case SmimeCheck::Result::valid:
        return c.content;
      case SmimeCheck::Result::not_smime:
        problem(path, "not signed (not an S/MIME document)");
        return std::nullopt;
      case SmimeCheck::Result::bad_signature:
        problem(path, "tampered: the signature does not match the document");
        return std::nullopt;
      case SmimeCheck::Result::untrusted_signer:
        problem(path, "signed by another CA, not by " + subject_name(ca));
        return std::nullopt;
    }
    return std::nullopt;
  }

  void private_key_mode(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;  // read() names it
    if (st.st_mode & 077) {
      char mode[8];
      std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
      problem(path, std::string("private key readable by group or others (mode ") + mode + "; chmod 600)");
    }
  }

  void role(const dds::SecurityFiles& files, dds::Role role, const X509* ca) {
    const std::string name(dds::role_name(role));
    Cert cert = certificate(files.identity_certificate(role));
    if (cert && !issued_by(cert.get(), ca))
      problem(files.identity_certificate(role),
              "signed by another CA (issuer " + issuer_name(cert.get()) + "), not by " + subject_name(ca));
    const std::string key_path = files.identity_key(role);
    private_key_mode(key_path);
    if (const auto pem = read(key_path)) {
      try {
        Key key = private_key_from_pem(*pem, key_path);
        if (cert && !key_matches(cert.get(), key.get()))
          problem(key_path, "does not match the certificate " + files.identity_certificate(role));
      } catch (const std::exception&) {
        problem(key_path, "not a PEM private key (or one with a password)");
      }
    }
    const auto permissions = signed_document(files.permissions(role), ca);
    if (permissions && cert) {
      const std::string subject = subject_name(cert.get());
      const auto grants = grant_subjects(*permissions);
      if (std::find(grants.begin(), grants.end(), subject) == grants.end())
        problem(files.permissions(role), "no grant for " + name + "'s identity " + subject);
    }
  }
};

}  // namespace

std::vector<std::string> check_setup(const dds::SecurityFiles& files) {
  Checker c;
  Cert ca = c.certificate(files.ca_certificate());
  if (!ca) return c.problems;  // nothing else can be checked without the CA
  c.signed_document(files.governance(), ca.get());
  for (dds::Role role : dds::kAllRoles)
    c.role(files, role, ca.get());
  return c.problems;
}

}  // namespace ildvs::tools::security
