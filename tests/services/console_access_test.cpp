// Who may use the console (console/console_access.hpp): host names,
// state-changing requests, the operator's password.

#include "console/console_access.hpp"

#include <gtest/gtest.h>

namespace windpitch::services {
namespace {

const std::vector<std::string> kHosts = allowed_hosts("127.0.0.1", 8080, {"console.farm.example"});
const std::string kToken(64, 'a');

PostHeaders good() { return {"127.0.0.1:8080", "http://127.0.0.1:8080", "application/json", kToken}; }

TEST(ConsoleAccess, AnswersToLoopbackItsAddressAndTheNamesGivenOnly) {
  for (const char* host : {"127.0.0.1:8080", "localhost:8080", "LOCALHOST:8080", "[::1]:8080",
                           "console.farm.example:8080"}) {
    EXPECT_EQ(refuse_request(kHosts, kToken, {host, "", "", ""}, false), "") << host;
  }
  for (const char* host : {"evil.example:8080", "127.0.0.1:8081", "127.0.0.1", "", "console.farm.example"}) {
    EXPECT_NE(refuse_request(kHosts, kToken, {host, "", "", ""}, false), "") << host;
  }
  EXPECT_EQ(allowed_hosts("0.0.0.0", 80, {}).size(), 3u);  // the wildcard is no name
  EXPECT_TRUE(is_loopback_address("127.0.0.2"));
  EXPECT_TRUE(is_loopback_address("::1"));
  EXPECT_FALSE(is_loopback_address("0.0.0.0"));
  EXPECT_FALSE(is_loopback_address("10.0.0.1"));
  EXPECT_FALSE(is_loopback_address("1270.0.0.1"));
}

TEST(ConsoleAccess, AnOrderNeedsItsOwnOriginJsonAndTheToken) {
  EXPECT_EQ(refuse_request(kHosts, kToken, good(), true), "");
  PostHeaders no_origin = good();
  no_origin.origin = "";  // curl, a script: no Origin is no other site
  EXPECT_EQ(refuse_request(kHosts, kToken, no_origin, true), "");
  PostHeaders with_charset = good();
  with_charset.content_type = "application/json; charset=utf-8";
  EXPECT_EQ(refuse_request(kHosts, kToken, with_charset, true), "");

  PostHeaders h = good();
  h.origin = "http://evil.example";
  EXPECT_NE(refuse_request(kHosts, kToken, h, true).find("another site"), std::string::npos);
  h = good();
  h.origin = "null";  // a sandboxed frame, a file: page
  EXPECT_NE(refuse_request(kHosts, kToken, h, true), "");
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data",
                           "application/jsonp", ""}) {
    h = good();
    h.content_type = type;
    EXPECT_NE(refuse_request(kHosts, kToken, h, true).find("JSON"), std::string::npos) << type;
  }
  for (const std::string& token : {std::string(), std::string(63, 'a'), std::string(64, 'b'), kToken + "a"}) {
    h = good();
    h.token = token;
    EXPECT_NE(refuse_request(kHosts, kToken, h, true).find("token"), std::string::npos) << token;
  }
  // Behind a TLS proxy: the browser's Origin leaves out the default port.
  const auto proxied = allowed_hosts("127.0.0.1", 8080, {"console.farm.example:443"});
  EXPECT_EQ(refuse_request(proxied, kToken, {"console.farm.example:443", "https://console.farm.example",
                                             "application/json", kToken}, true), "");
  EXPECT_NE(refuse_request(proxied, kToken, {"console.farm.example:443", "http://console.farm.example",
                                             "application/json", kToken}, true), "");
  // A GET needs no token: it changes nothing (and the page must first fetch it).
  h = good();
  h.token = "";
  EXPECT_EQ(refuse_request(kHosts, kToken, h, false), "");
}

TEST(ConsoleAccess, TokensAreFreshAndLong) {
  const std::string a = make_session_token(), b = make_session_token();
  EXPECT_EQ(a.size(), 64u);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST(ConsoleAccess, APasswordMatchesItsSaltedHashOnly) {
  const std::string hashed = hash_password("correct horse battery", 10000);
  EXPECT_EQ(hashed.rfind("pbkdf2-sha256:10000:", 0), 0u);
  EXPECT_NE(hashed, hash_password("correct horse battery", 10000));  // salted
  EXPECT_TRUE(password_matches("correct horse battery", hashed));
  EXPECT_FALSE(password_matches("correct horse batterY", hashed));
  EXPECT_FALSE(password_matches("", hashed));
  for (const char* bad : {"", "plain", "pbkdf2-sha256:10000:zz:00", "md5:10000:00:00", "pbkdf2-sha256:100:00:00",
                          "pbkdf2-sha256:x:00:00", "pbkdf2-sha256:10000:00"}) {
    EXPECT_THROW(password_matches("x", bad), std::invalid_argument) << bad;
  }
}

TEST(ConsoleAccess, BasicAuthorizationGivesItsPassword) {
  EXPECT_EQ(basic_auth_password("Basic b3BlcmF0b3I6c2VjcmV0"), "secret");   // operator:secret
  EXPECT_EQ(basic_auth_password("basic b3A6YTpiOmM="), "a:b:c");            // op:a:b:c
  EXPECT_EQ(basic_auth_password("Basic b3A6"), "");                         // op:
  EXPECT_FALSE(basic_auth_password(""));
  EXPECT_FALSE(basic_auth_password("Bearer b3BlcmF0b3I6c2VjcmV0"));
  EXPECT_FALSE(basic_auth_password("Basic !!!!"));
  EXPECT_FALSE(basic_auth_password("Basic bm9jb2xvbg=="));  // "nocolon"
  EXPECT_FALSE(basic_auth_password("Basic " + std::string(2000, 'A')));
}

}  // namespace
}  // namespace windpitch::services
