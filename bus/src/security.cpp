#include "windpitch/bus/security.hpp"

#include <filesystem>
#include <fstream>

#include "windpitch/bus/participant.hpp"

namespace windpitch::bus {
namespace {

// Fast DDS takes file://PATH only; Cyclone file:PATH.
std::string fastdds_uri(const std::string& path) { return "file://" + path; }
std::string uri(const std::string& path) { return "file:" + path; }

}  // namespace

SecurityFiles security_files(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  const fs::path root = fs::absolute(dir, ignored);
  std::string missing;
  const auto file = [&](const char* name) {
    const fs::path p = root / name;
    if (!fs::is_regular_file(p) || !std::ifstream(p)) missing += std::string(missing.empty() ? "" : ", ") + name;
    return p.string();
  };
  SecurityFiles f{file("identity_ca.pem"), file("cert.pem"),       file("key.pem"),
                  file("permissions_ca.pem"), file("governance.p7s"), file("permissions.p7s")};
  if (!missing.empty()) {
    throw BusError("DDS Security: " + root.string() + " lacks " + missing +
                   " (make a directory with scripts/make-security; docs/security.md)");
  }
  return f;
}

std::vector<std::pair<std::string, std::string>> security_properties(Vendor vendor, const SecurityFiles& f) {
  if (vendor == Vendor::fastdds) {
    return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
            {"dds.sec.auth.builtin.PKI-DH.identity_ca", fastdds_uri(f.identity_ca)},
            {"dds.sec.auth.builtin.PKI-DH.identity_certificate", fastdds_uri(f.identity_certificate)},
            {"dds.sec.auth.builtin.PKI-DH.private_key", fastdds_uri(f.private_key)},
            {"dds.sec.access.plugin", "builtin.Access-Permissions"},
            {"dds.sec.access.builtin.Access-Permissions.permissions_ca", fastdds_uri(f.permissions_ca)},
            {"dds.sec.access.builtin.Access-Permissions.governance", fastdds_uri(f.governance)},
            {"dds.sec.access.builtin.Access-Permissions.permissions", fastdds_uri(f.permissions)},
            {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
  }
  // Debian keeps Cyclone's plugins out of the loader's path (WINDPITCH_CYCLONE_SECURITY_DIR, found at build time).
  const std::string lib = std::string(WINDPITCH_CYCLONE_SECURITY_DIR) + "/libdds_security_";
  return {{"dds.sec.auth.library.path", lib + "auth.so"},
          {"dds.sec.auth.library.init", "init_authentication"},
          {"dds.sec.auth.library.finalize", "finalize_authentication"},
          {"dds.sec.crypto.library.path", lib + "crypto.so"},
          {"dds.sec.crypto.library.init", "init_crypto"},
          {"dds.sec.crypto.library.finalize", "finalize_crypto"},
          {"dds.sec.access.library.path", lib + "ac.so"},
          {"dds.sec.access.library.init", "init_access_control"},
          {"dds.sec.access.library.finalize", "finalize_access_control"},
          {"dds.sec.auth.identity_ca", uri(f.identity_ca)},
          {"dds.sec.auth.identity_certificate", uri(f.identity_certificate)},
          {"dds.sec.auth.private_key", uri(f.private_key)},
          {"dds.sec.access.permissions_ca", uri(f.permissions_ca)},
          {"dds.sec.access.governance", uri(f.governance)},
          {"dds.sec.access.permissions", uri(f.permissions)}};
}

}  // namespace windpitch::bus
