#include "db/sqlite.hpp"

#include <sqlite3.h>

#include <mutex>

namespace aspectlab::db {

Connection::Connection(const std::string& path, Mode mode) : path_(path) {
  // SQLite's memory statistics take one process-wide mutex per allocation, which readers on
  // several threads then queue on; nothing here reads those statistics.
  static std::once_flag configured;
  std::call_once(configured, [] { sqlite3_config(SQLITE_CONFIG_MEMSTATUS, 0); });
  const int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX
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

Connection::~Connection() { sqlite3_close_v2(db_); }

void Connection::fail(const std::string& what) const {
  throw DbError(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
}

void Connection::execute_script(std::string_view sql) {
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

std::int64_t Connection::last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
int Connection::changes() const { return sqlite3_changes(db_); }

Statement::Statement(Connection& c, std::string_view sql) : c_(c) {
  if (sqlite3_prepare_v2(c.handle(), sql.data(), int(sql.size()), &s_, nullptr) != SQLITE_OK)
    c.fail("prepare '" + std::string(sql.substr(0, 60)) + "'");
}
Statement::~Statement() { sqlite3_finalize(s_); }

Statement& Statement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(s_, i, v) != SQLITE_OK) c_.fail("bind");
  return *this;
}
Statement& Statement::bind(int i, double v) {
  if (sqlite3_bind_double(s_, i, v) != SQLITE_OK) c_.fail("bind");
  return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
  if (sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT) != SQLITE_OK) c_.fail("bind");
  return *this;
}
Statement& Statement::bind_blob(int i, std::string_view v) {
  if (sqlite3_bind_blob(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT) != SQLITE_OK) c_.fail("bind");
  return *this;
}
Statement& Statement::bind(int i, std::nullptr_t) {
  if (sqlite3_bind_null(s_, i) != SQLITE_OK) c_.fail("bind");
  return *this;
}
Statement& Statement::bind(int i, const std::optional<std::string>& v) {
  return v ? bind(i, std::string_view(*v)) : bind(i, nullptr);
}

bool Statement::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  c_.fail("step");
}
void Statement::run() {
  while (step()) {}
}
void Statement::reset() {
  sqlite3_reset(s_);
  sqlite3_clear_bindings(s_);
}

std::int64_t Statement::int64(int col) const { return sqlite3_column_int64(s_, col); }
double Statement::real(int col) const { return sqlite3_column_double(s_, col); }
bool Statement::is_null(int col) const { return sqlite3_column_type(s_, col) == SQLITE_NULL; }
std::string Statement::text(int col) const {
  const unsigned char* t = sqlite3_column_text(s_, col);
  return t ? std::string(reinterpret_cast<const char*>(t), std::size_t(sqlite3_column_bytes(s_, col))) : std::string();
}

std::string Statement::blob(int col) const {
  const void* b = sqlite3_column_blob(s_, col);
  return b ? std::string(static_cast<const char*>(b), std::size_t(sqlite3_column_bytes(s_, col))) : std::string();
}

Transaction::Transaction(Connection& c) : c_(c) { Statement(c_, "BEGIN IMMEDIATE").run(); }
Transaction::~Transaction() {
  if (!done_) {
    try {
      Statement(c_, "ROLLBACK").run();
    } catch (...) {}
  }
}
void Transaction::commit() {
  Statement(c_, "COMMIT").run();
  done_ = true;
}

}  // namespace aspectlab::db
