// A fresh PostgreSQL database for one test, in the throwaway cluster `./lab test` starts
// (tools/throwaway_postgres.sh; its maintenance URL in ASPECTLAB_TEST_POSTGRES). Without that
// variable the PostgreSQL half of a suite skips, unless ASPECTLAB_REQUIRE_POSTGRES is set (as
// ./lab test sets it), when it fails.
#pragma once
#include <cstdlib>
#include <optional>
#include <string>

#include <unistd.h>

#include "db/sql.hpp"

namespace aspectlab::testing {

inline std::optional<std::string> postgres_for_tests() {
  const char* url = std::getenv("ASPECTLAB_TEST_POSTGRES");
  if (!url || !*url) return std::nullopt;
  return std::string(url);
}

inline bool postgres_required() {
  const char* r = std::getenv("ASPECTLAB_REQUIRE_POSTGRES");
  return r && *r && std::string(r) != "0";
}

// Drops (if there) and creates a database named after `label` and this process; its URL.
inline std::string fresh_postgres_database(const std::string& maintenance_url, const std::string& label) {
  std::string name = "t" + std::to_string(getpid()) + "_";
  for (char c : label) name += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
  if (name.size() > 63) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a keeps long names apart
    for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
    name = name.substr(0, 46) + "_" + std::to_string(h % 10'000'000'000'000'000ull);
  }
  {
    db::Connection admin(maintenance_url);
    admin.execute_script("DROP DATABASE IF EXISTS " + name + " WITH (FORCE)");
    admin.execute_script("CREATE DATABASE " + name);
  }
  const auto slash = maintenance_url.rfind('/');
  return maintenance_url.substr(0, slash + 1) + name;
}

}  // namespace aspectlab::testing
