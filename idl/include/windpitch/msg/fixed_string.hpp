#pragma once
// A bounded IDL string (string<N>) as plain data: N characters and a NUL, the
// memory layout of Cyclone's char[N+1], so a sample never allocates.

#include <cstddef>
#include <cstring>
#include <string_view>

namespace windpitch::msg {

template <std::size_t N>
struct FixedString {
  char data[N + 1]{};

  static constexpr std::size_t capacity() { return N; }

  // Copies at most N characters of text; longer text is cut (never overflows).
  void assign(std::string_view text) {
    const std::size_t n = text.size() < N ? text.size() : N;
    std::memcpy(data, text.data(), n);
    std::memset(data + n, 0, N + 1 - n);
  }
  FixedString& operator=(std::string_view text) {
    assign(text);
    return *this;
  }

  const char* c_str() const { return data; }
  std::string_view view() const { return std::string_view(data, ::strnlen(data, N)); }
  bool empty() const { return data[0] == '\0'; }

  friend bool operator==(const FixedString& a, const FixedString& b) { return a.view() == b.view(); }
  friend bool operator!=(const FixedString& a, const FixedString& b) { return !(a == b); }
};

}  // namespace windpitch::msg
