#pragma once
// DDS Security for a participant: the files of its identity and of the
// domain's signed documents, as both vendors' builtin plugins take them
// (PKI-DH authentication, permissions access control, AES-GCM-GMAC crypto).
// One directory holds them under fixed names (scripts/make-security makes
// such directories; docs/security.md says what each file is).

#include <string>
#include <utility>
#include <vector>

#include "windpitch/bus/vendor.hpp"

namespace windpitch::bus {

struct SecurityFiles {
  std::string identity_ca;           // CA certificate that signed every identity [PEM]
  std::string identity_certificate;  // this participant's certificate [PEM]
  std::string private_key;           // its private key [PEM]
  std::string permissions_ca;        // CA certificate that signed the two documents [PEM]
  std::string governance;            // the domain's rules, signed [S/MIME]
  std::string permissions;           // who may publish and subscribe what, signed [S/MIME]

  bool enabled() const { return !identity_certificate.empty(); }
};

// The files of DIR (identity_ca.pem, cert.pem, key.pem, permissions_ca.pem,
// governance.p7s, permissions.p7s), made absolute; throws BusError naming
// every one that is missing or unreadable.
SecurityFiles security_files(const std::string& dir);

// The participant properties both vendors read, "dds.sec...." name and
// value, for `files` on `vendor`'s plugins (Cyclone's need their library
// paths; Fast DDS's are built in).
std::vector<std::pair<std::string, std::string>> security_properties(Vendor vendor, const SecurityFiles& files);

}  // namespace windpitch::bus
