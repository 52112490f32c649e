#include "console_access.hpp"

#include <openssl/evp.h>
#include <openssl/rand.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

namespace windpitch::services {
namespace {

std::string to_hex(const unsigned char* bytes, std::size_t n) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out += digits[bytes[i] >> 4];
    out += digits[bytes[i] & 0xf];
  }
  return out;
}

std::vector<unsigned char> from_hex(const std::string& hex) {
  if (hex.empty() || hex.size() % 2 != 0) throw std::invalid_argument("not hex: " + hex);
  std::vector<unsigned char> out;
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    if (!std::isxdigit(static_cast<unsigned char>(hex[i])) || !std::isxdigit(static_cast<unsigned char>(hex[i + 1]))) {
      throw std::invalid_argument("not hex: " + hex);
    }
    out.push_back(static_cast<unsigned char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

std::vector<unsigned char> random_bytes(std::size_t n) {
  std::vector<unsigned char> out(n);
  if (RAND_bytes(out.data(), static_cast<int>(n)) != 1) throw std::runtime_error("no random bytes from OpenSSL");
  return out;
}

std::vector<unsigned char> pbkdf2(const std::string& password, const std::vector<unsigned char>& salt, int iterations) {
  std::vector<unsigned char> out(32);
  if (PKCS5_PBKDF2_HMAC(password.data(), static_cast<int>(password.size()), salt.data(), static_cast<int>(salt.size()),
                        iterations, EVP_sha256(), static_cast<int>(out.size()), out.data()) != 1) {
    throw std::runtime_error("PBKDF2 failed");
  }
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (std::size_t at; (at = s.find(sep, from)) != std::string::npos; from = at + 1) parts.push_back(s.substr(from, at - from));
  parts.push_back(s.substr(from));
  return parts;
}

// Whether an Origin is this host: browsers leave the default port out of it.
bool same_site(const std::string& origin, const std::string& host) {
  const auto ends_with = [&host](const std::string& tail) {
    return host.size() > tail.size() && host.compare(host.size() - tail.size(), tail.size(), tail) == 0;
  };
  const std::string bare = host.substr(0, host.rfind(':'));
  return origin == "http://" + host || origin == "https://" + host ||
         (ends_with(":443") && origin == "https://" + bare) || (ends_with(":80") && origin == "http://" + bare);
}

}  // namespace

bool is_loopback_address(const std::string& address) {
  return address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

std::vector<std::string> allowed_hosts(const std::string& listen_address, int port,
                                       const std::vector<std::string>& extra_names) {
  const std::string p = ":" + std::to_string(port);
  std::vector<std::string> hosts{"127.0.0.1" + p, "localhost" + p, "[::1]" + p};
  const std::string listen = listen_address.find(':') != std::string::npos ? "[" + listen_address + "]" : listen_address;
  if (listen != "0.0.0.0" && listen != "[::]") hosts.push_back(lower(listen) + p);
  for (const std::string& name : extra_names) {
    hosts.push_back(lower(name.find(':') != std::string::npos ? name : name + p));
  }
  return hosts;
}

std::string make_session_token() {
  const auto bytes = random_bytes(32);
  return to_hex(bytes.data(), bytes.size());
}

bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ |= static_cast<unsigned char>(a[i] ^ b[i]);
  return differ == 0;
}

std::string refuse_request(const std::vector<std::string>& hosts, const std::string& token, const PostHeaders& request,
                           bool state_changing) {
  const std::string host = lower(request.host);
  if (std::find(hosts.begin(), hosts.end(), host) == hosts.end()) {
    return "this console does not answer to the host name given (" + request.host.substr(0, 64) + ")";
  }
  if (!state_changing) return "";
  if (!request.origin.empty() && !same_site(lower(request.origin), host)) {
    return "a request from another site (Origin " + request.origin.substr(0, 64) + ") is refused";
  }
  const std::string type = lower(request.content_type);
  if (type != "application/json" && type.rfind("application/json;", 0) != 0) {
    return "the body must be JSON (Content-Type: application/json)";
  }
  if (request.token.empty() || !same_secret(request.token, token)) {
    return "no valid console token (X-Windpitch-Token, from /api/session)";
  }
  return "";
}

std::string hash_password(const std::string& password, int iterations) {
  const auto salt = random_bytes(16);
  const auto hash = pbkdf2(password, salt, iterations);
  return "pbkdf2-sha256:" + std::to_string(iterations) + ":" + to_hex(salt.data(), salt.size()) + ":" +
         to_hex(hash.data(), hash.size());
}

bool password_matches(const std::string& password, const std::string& hashed) {
  const auto parts = split(hashed, ':');
  if (parts.size() != 4 || parts[0] != "pbkdf2-sha256") {
    throw std::invalid_argument("not a password hash of the form pbkdf2-sha256:ITERATIONS:SALT:HASH");
  }
  int iterations = 0;
  try {
    iterations = std::stoi(parts[1]);
  } catch (const std::exception&) {
    throw std::invalid_argument("the hash's iteration count is not a number");
  }
  if (iterations < 10000) throw std::invalid_argument("the hash's iteration count is below 10000");
  const auto expected = from_hex(parts[3]);
  const auto got = pbkdf2(password, from_hex(parts[2]), iterations);
  return expected.size() == got.size() &&
         same_secret(std::string(got.begin(), got.end()), std::string(expected.begin(), expected.end()));
}

std::optional<std::string> basic_auth_password(const std::string& authorization) {
  if (lower(authorization.substr(0, 6)) != "basic ") return std::nullopt;
  const std::string encoded = authorization.substr(6);
  if (encoded.empty() || encoded.size() > 1024 || encoded.size() % 4 != 0) return std::nullopt;
  std::string decoded(encoded.size() / 4 * 3, '\0');
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(decoded.data()),
                                reinterpret_cast<const unsigned char*>(encoded.data()), static_cast<int>(encoded.size()));
  if (n < 0) return std::nullopt;
  std::size_t length = static_cast<std::size_t>(n);
  for (std::size_t i = encoded.size(); i > 0 && encoded[i - 1] == '='; --i) --length;  // padding decodes to zeros
  decoded.resize(length);
  const std::size_t colon = decoded.find(':');
  if (colon == std::string::npos) return std::nullopt;
  return decoded.substr(colon + 1);
}

}  // namespace windpitch::services
