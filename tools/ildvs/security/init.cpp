// `ildvs security init DIR`: a complete DDS Security set-up for one robot cell, laid out as dds/security.hpp
// describes: a CA, one identity per role, the governance document and one permissions document per role, all
// signed by the CA. Private keys are written 0600; every file atomically; an existing set-up is kept unless
// --force.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "cli/args.hpp"
#include "documents.hpp"
#include "fileio/atomic_file.hpp"
#include "pki.hpp"
#include "security_commands.hpp"

namespace ildvs::tools::security {
namespace {

namespace fs = std::filesystem;

constexpr unsigned kPrivate = 0600;
constexpr unsigned kPublic = 0644;

std::uint64_t random_serial() {
  std::random_device rd;
  return ((static_cast<std::uint64_t>(rd()) << 32) ^ rd()) &
         0x7fff'ffff'ffff'ffffULL;  // positive ASN.1 integer
}

void make_dir(const std::string& path, unsigned mode) {
  fs::create_directories(path);
  ::chmod(path.c_str(), static_cast<mode_t>(mode));
}

// Writes one artifact and says so: the progress line of `init`.
void write(const std::string& path, const std::string& bytes, unsigned mode, const std::string& what) {
  fileio::write_file_atomically(path, bytes, mode);
  std::printf("wrote %s (%s)\n", path.c_str(), what.c_str());
  std::fflush(stdout);
}

// The first file of an existing set-up found in `files.dir`, or "".
std::string existing_setup_file(const dds::SecurityFiles& files) {
  std::vector<std::string> paths{files.ca_certificate(), files.ca_key(), files.governance()};
  for (dds::Role r : dds::kAllRoles)
    paths.push_back(files.role_dir(r));
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::exists(p, ec)) return p;
  }
  return "";
}

}  // namespace

int init_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs security init",
      "Make a DDS Security set-up: a CA, one identity per role (controld, perception, operator, "
      "observer), the governance and permissions documents signed by the CA.");
  std::string dir, protection = "encrypt";
  int days = 3650, start_days = 0;
  bool force = false, simulation = false;
  args.positional("DIR", dir, "the set-up directory (config/dds.yaml's security.dir)")
      .option("--days", days, "validity of the certificates and permissions, in days")
      .option("--start-days", start_days,
              "validity starts this many days from now (negative: back-dated; tests of `check` use it)")
      .choice(
          "--protection", protection, {"encrypt", "sign"},
          "wire protection of data, metadata, discovery and RTPS messages (docs/benchmarks.md has the cost)")
      .flag("--simulation", simulation,
            "a simulated cell (ildvs demo, perception-sim): perception may also read status (it renders from "
            "the "
            "robot's pose) and the operator features (the demo's plots); not for a cell with a real camera")
      .flag("--force", force, "replace an existing set-up in DIR")
      .epilog(
          "Files (see docs/dds.md, \"Security\"): ca/ca_cert.pem, ca/ca_key.pem (keep the CA key off the "
          "robot PC "
          "once the set-up is made), governance.p7s, and <role>/identity_cert.pem, <role>/identity_key.pem "
          "(0600), "
          "<role>/permissions.p7s for each role.\n"
          "exit status: 0 made, 1 refused (an existing set-up without --force), 2 bad arguments");
  if (auto rc = args.parse(argc, argv)) return *rc;
  if (days <= 0) throw std::invalid_argument("--days must be > 0");
  const dds::SecurityFiles files{fs::absolute(dir).lexically_normal().string()};
  if (const std::string existing = existing_setup_file(files); !existing.empty() && !force) {
    std::fprintf(stderr, "ildvs security init: %s already holds a set-up (%s); --force replaces it\n",
                 files.dir.c_str(), existing.c_str());
    return 1;
  }
  const std::int64_t now =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  const std::int64_t not_before = now + std::int64_t{start_days} * 86400;
  const std::int64_t not_after = not_before + std::int64_t{days} * 86400;
  const std::string validity =
      "valid " + utc_text(not_before, "%Y-%m-%d") + " to " + utc_text(not_after, "%Y-%m-%d");
  const Protection kind = protection == "sign" ? Protection::sign : Protection::encrypt;

  make_dir(files.dir, 0755);
  make_dir(files.dir + "/ca", 0700);
  Key ca_key = generate_p256_key();
  Cert ca = make_certificate({"ildvs CA", not_before, not_after, random_serial(), true}, ca_key.get(),
                             nullptr, ca_key.get());
  write(files.ca_key(), to_pem(ca_key.get()), kPrivate, "CA private key, EC P-256");
  write(files.ca_certificate(), to_pem(ca.get()), kPublic, "CA certificate, CN=ildvs CA, " + validity);
  write(files.governance(), smime_sign(governance_xml(kind), ca.get(), ca_key.get()), kPublic,
        std::string("governance, ") + protection_kind(kind) + ", signed by the CA");

  for (dds::Role role : dds::kAllRoles) {
    const std::string name(dds::role_name(role));
    make_dir(files.role_dir(role), 0755);
    Key key = generate_p256_key();
    Cert cert = make_certificate({name, not_before, not_after, random_serial(), false}, key.get(), ca.get(),
                                 ca_key.get());
    const std::string subject = subject_name(cert.get());
    write(files.identity_key(role), to_pem(key.get()), kPrivate, name + " private key, EC P-256, mode 0600");
    write(files.identity_certificate(role), to_pem(cert.get()), kPublic,
          name + " certificate, " + subject + ", " + validity);
    const Rights rights = rights_of(role, simulation);
    write(files.permissions(role),
          smime_sign(permissions_xml(name, subject, rights, not_before, not_after), ca.get(), ca_key.get()),
          kPublic,
          name + " permissions, publish [" + std::to_string(rights.publish.size()) + "] subscribe [" +
              std::to_string(rights.subscribe.size()) + "], signed by the CA");
  }
  std::printf("DDS Security set-up in %s: check it with `ildvs security check %s`\n", files.dir.c_str(),
              files.dir.c_str());
  return 0;
}

}  // namespace ildvs::tools::security
