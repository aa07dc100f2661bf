#include "server/http_types.hpp"

#include <cctype>

#include <optional>
#include <stdexcept>
#include <string_view>

namespace aspectlab::server {

std::string url_decode(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%') {
      auto hex = [&](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
      };
      if (i + 2 >= s.size()) throw std::invalid_argument("truncated %-escape");
      const int hi = hex(s[i + 1]), lo = hex(s[i + 2]);
      if (hi < 0 || lo < 0) throw std::invalid_argument("bad %-escape");
      out += char(hi * 16 + lo);
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

namespace {

// Where `s` stops being well-formed UTF-8 (RFC 3629), or nothing when it is.
std::optional<std::size_t> first_non_utf8(std::string_view s) {
  // Well-formed sequences by lead byte (RFC 3629): the length, and the range the second byte may
  // take, which rules out overlong forms, UTF-16 surrogates and code points past U+10FFFF.
  struct Lead {
    unsigned char from, to;
    std::size_t length;
    unsigned char second_from, second_to;
  };
  static constexpr Lead kLeads[] = {{0xC2, 0xDF, 2, 0x80, 0xBF}, {0xE0, 0xE0, 3, 0xA0, 0xBF},
                                    {0xE1, 0xEC, 3, 0x80, 0xBF}, {0xED, 0xED, 3, 0x80, 0x9F},
                                    {0xEE, 0xEF, 3, 0x80, 0xBF}, {0xF0, 0xF0, 4, 0x90, 0xBF},
                                    {0xF1, 0xF3, 4, 0x80, 0xBF}, {0xF4, 0xF4, 4, 0x80, 0x8F}};
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {  // ASCII, nearly every byte of a request
      ++i;
      continue;
    }
    const Lead* lead = nullptr;
    for (const Lead& l : kLeads)
      if (c >= l.from && c <= l.to) {
        lead = &l;
        break;
      }
    if (!lead || i + lead->length > s.size()) return i;
    for (std::size_t k = 1; k < lead->length; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      const unsigned char lo = k == 1 ? lead->second_from : 0x80, hi = k == 1 ? lead->second_to : 0xBF;
      if (b < lo || b > hi) return i;
    }
    i += lead->length;
  }
  return std::nullopt;
}

// Decoded text goes into JSON and SQL: it must be UTF-8.
std::string decode_utf8(const std::string& s, const char* what) {
  std::string out = url_decode(s);
  if (const auto at = first_non_utf8(out))
    throw std::invalid_argument(std::string(what) + " is not UTF-8 once its %-escapes are decoded (byte " +
                                std::to_string(*at + 1) + " of the decoded text)");
  return out;
}

}  // namespace

ParsedTarget parse_target(const std::string& target) {
  ParsedTarget t;
  const auto q = target.find('?');
  t.path = decode_utf8(target.substr(0, q), "the request path");
  if (q == std::string::npos) return t;
  std::string rest = target.substr(q + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const auto amp = rest.find('&', start);
    const std::string part = rest.substr(start, amp == std::string::npos ? std::string::npos : amp - start);
    if (!part.empty()) {
      const auto eq = part.find('=');
      t.query.emplace_back(
          decode_utf8(part.substr(0, eq), "a query parameter's name"),
          eq == std::string::npos ? "" : decode_utf8(part.substr(eq + 1), "a query parameter's value"));
    }
    if (amp == std::string::npos) break;
    start = amp + 1;
  }
  return t;
}

bool is_json_media_type(const std::string& content_type) {
  static const std::string json = "application/json";
  if (content_type.size() < json.size()) return false;
  for (std::size_t i = 0; i < json.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(content_type[i])) != json[i]) return false;
  return content_type.size() == json.size() || content_type[json.size()] == ';' || content_type[json.size()] == ' ';
}

}  // namespace aspectlab::server
