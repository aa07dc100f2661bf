// The SQLite backend of the SQL layer (db/sql_driver.hpp).
#include <sqlite3.h>

#include <mutex>

#include "db/sql_driver.hpp"

namespace aspectlab::db {
namespace {

class SqliteDriver;

class SqliteCursor final : public Cursor {
 public:
  SqliteCursor(SqliteDriver& d, std::string_view sql);
  ~SqliteCursor() override { sqlite3_finalize(s_); }

  void bind_int64(int i, std::int64_t v) override { check(sqlite3_bind_int64(s_, i, v)); }
  void bind_real(int i, double v) override { check(sqlite3_bind_double(s_, i, v)); }
  void bind_text(int i, std::string_view v) override {
    check(sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT));
  }
  void bind_blob(int i, std::string_view v) override {
    check(sqlite3_bind_blob(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT));
  }
  void bind_null(int i, NullOf) override { check(sqlite3_bind_null(s_, i)); }
  bool step() override;
  void reset() override {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::int64_t int64(int col) const override { return sqlite3_column_int64(s_, col); }
  double real(int col) const override { return sqlite3_column_double(s_, col); }
  bool is_null(int col) const override { return sqlite3_column_type(s_, col) == SQLITE_NULL; }
  std::string text(int col) const override {
    const unsigned char* t = sqlite3_column_text(s_, col);
    return t ? std::string(reinterpret_cast<const char*>(t), std::size_t(sqlite3_column_bytes(s_, col)))
             : std::string();
  }
  std::string blob(int col) const override {
    const void* b = sqlite3_column_blob(s_, col);
    return b ? std::string(static_cast<const char*>(b), std::size_t(sqlite3_column_bytes(s_, col))) : std::string();
  }

 private:
  void check(int rc);
  SqliteDriver& d_;
  sqlite3_stmt* s_ = nullptr;
};

class SqliteDriver final : public Driver {
 public:
  SqliteDriver(const std::string& path, Connection::Mode mode) : path_(path) {
    // SQLite's memory statistics take one process-wide mutex per allocation, which readers on
    // several threads then queue on; nothing here reads those statistics.
    static std::once_flag configured;
    std::call_once(configured, [] { sqlite3_config(SQLITE_CONFIG_MEMSTATUS, 0); });
    const int flags = mode == Connection::Mode::ReadOnly
                          ? SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX
                          : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX;
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      db_ = nullptr;
      throw DbError(path + ": cannot open database: " + msg);
    }
    sqlite3_busy_timeout(db_, 5000);
    sqlite3_extended_result_codes(db_, 1);
  }
  ~SqliteDriver() override { sqlite3_close_v2(db_); }

  Dialect dialect() const override { return Dialect::Sqlite; }
  std::unique_ptr<Cursor> prepare(std::string_view sql) override { return std::make_unique<SqliteCursor>(*this, sql); }
  void execute_script(std::string_view sql) override {
    const char* p = sql.data();
    const char* end = sql.data() + sql.size();
    while (p < end) {
      sqlite3_stmt* s = nullptr;
      const char* tail = nullptr;
      if (sqlite3_prepare_v2(db_, p, int(end - p), &s, &tail) != SQLITE_OK) fail("prepare");
      if (s) {
        int rc;
        while ((rc = sqlite3_step(s)) == SQLITE_ROW) {}
        sqlite3_finalize(s);
        if (rc != SQLITE_DONE) fail("execute");
      }
      p = tail;
    }
  }
  void begin_write() override { execute_script("BEGIN IMMEDIATE"); }
  void commit() override { execute_script("COMMIT"); }
  void rollback() override { execute_script("ROLLBACK"); }

  [[noreturn]] void fail(const std::string& what) const {
    throw DbError(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* handle() { return db_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

SqliteCursor::SqliteCursor(SqliteDriver& d, std::string_view sql) : d_(d) {
  if (sqlite3_prepare_v2(d.handle(), sql.data(), int(sql.size()), &s_, nullptr) != SQLITE_OK)
    d.fail("prepare '" + std::string(sql.substr(0, 60)) + "'");
}

void SqliteCursor::check(int rc) {
  if (rc != SQLITE_OK) d_.fail("bind");
}

bool SqliteCursor::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  d_.fail("step");
}

}  // namespace

std::unique_ptr<Driver> open_sqlite(const std::string& path, Connection::Mode mode) {
  return std::make_unique<SqliteDriver>(path, mode);
}

}  // namespace aspectlab::db
