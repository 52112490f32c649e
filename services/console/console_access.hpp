#pragma once
// Who may use the console, and from where. The console changes a turbine's
// state (fault orders, acknowledgements), so a request is taken only if:
// - it names this console as its Host (a page on another site that resolves
//   its own name to 127.0.0.1, DNS rebinding, is refused);
// - a state-changing one (POST) comes from this console's own page: an
//   Origin, when the browser sends one, that is this console; a JSON content
//   type (a plain HTML form cannot send one); and the per-run token the page
//   fetched from /api/session (a page on another origin cannot read it);
// - off loopback, it carries the operator's password (HTTP Basic), checked
//   against a salted PBKDF2-SHA256 hash from the operator's file.
// Pure functions of the request's headers: tests/services checks them.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace windpitch::services {

// "host:port" forms this console answers to: loopback names, the address it
// listens on, and any the operator adds (a reverse proxy's public name).
std::vector<std::string> allowed_hosts(const std::string& listen_address, int port,
                                       const std::vector<std::string>& extra_names);
bool is_loopback_address(const std::string& address);

// A per-run token: 32 random bytes, hex.
std::string make_session_token();
// Compares without an early exit (no timing hint of how much matched).
bool same_secret(const std::string& a, const std::string& b);

struct PostHeaders {
  std::string host;          // Host
  std::string origin;        // Origin; empty when the browser sent none
  std::string content_type;  // Content-Type
  std::string token;         // X-Windpitch-Token
};
// Why a request is refused ("" when it is taken). `state_changing`: a POST.
std::string refuse_request(const std::vector<std::string>& hosts, const std::string& token,
                           const PostHeaders& request, bool state_changing);

// The operator's password, hashed: "pbkdf2-sha256:ITERATIONS:SALT_HEX:HASH_HEX".
std::string hash_password(const std::string& password, int iterations = 200000);
// Whether `password` matches `hashed`; throws std::invalid_argument when
// `hashed` is not in the format above.
bool password_matches(const std::string& password, const std::string& hashed);
// The password from an "Authorization: Basic ..." header (any user name);
// nullopt when the header is missing or malformed.
std::optional<std::string> basic_auth_password(const std::string& authorization);

}  // namespace windpitch::services
