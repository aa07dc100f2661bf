// A fresh PostgreSQL database for one test, in the throwaway cluster `./lab test` starts
// (tools/throwaway_postgres.sh; its maintenance URL in ASPECTLAB_TEST_POSTGRES). Without that
// variable the PostgreSQL half of a suite skips, unless ASPECTLAB_REQUIRE_POSTGRES is set (as
// ./lab test sets it), when it fails. BackendTest runs a fixture's tests once per backend.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/util/fnv.hpp"
#include "db/sql.hpp"

namespace aspectlab::db {
// Test names say the backend (gtest finds this by the type's namespace).
inline void PrintTo(Dialect d, std::ostream* os) { *os << (d == Dialect::Sqlite ? "SQLite" : "PostgreSQL"); }
}  // namespace aspectlab::db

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
    name = name.substr(0, 46) + "_" + std::to_string(fnv1a(name) % 10'000'000'000'000'000ull);  // apart
  }
  {
    db::Connection admin(maintenance_url);
    admin.execute_script("DROP DATABASE IF EXISTS " + name + " WITH (FORCE)");
    admin.execute_script("CREATE DATABASE " + name);
  }
  const auto slash = maintenance_url.rfind('/');
  return maintenance_url.substr(0, slash + 1) + name;
}

// A fixture whose tests run on each backend (INSTANTIATE_TEST_SUITE_P with kBackends): where_ is
// a fresh SQLite file in dir_, or a fresh database of the test cluster.
class BackendTest : public ::testing::TestWithParam<db::Dialect> {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string test = info->name(), name = test.substr(0, test.find('/'));
    const std::string suite = info->test_suite_name(), label = suite.substr(suite.rfind('/') + 1) + "_" + name;
    dir_ = std::filesystem::temp_directory_path() /
           ("aspectlab-" + label + "-" + std::to_string(getpid()) + (sqlite() ? "" : "-pg"));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    if (sqlite()) {
      where_ = (dir_ / "lab.db").string();
      return;
    }
    const auto cluster = postgres_for_tests();
    if (!cluster) {
      if (postgres_required()) FAIL() << "ASPECTLAB_TEST_POSTGRES is not set";
      GTEST_SKIP() << "no PostgreSQL for tests (ASPECTLAB_TEST_POSTGRES; ./lab test starts one)";
    }
    where_ = fresh_postgres_database(*cluster, label);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  bool sqlite() const { return GetParam() == db::Dialect::Sqlite; }

  std::filesystem::path dir_;
  std::string where_;  // the file, or the database's URL
};

inline const auto kBackends = ::testing::Values(db::Dialect::Sqlite, db::Dialect::Postgres);
inline std::string backend_name(const ::testing::TestParamInfo<db::Dialect>& info) {
  return info.param == db::Dialect::Sqlite ? "SQLite" : "PostgreSQL";
}

}  // namespace aspectlab::testing
