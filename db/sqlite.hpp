// A thin RAII layer over SQLite: a connection and prepared statements with typed binding.
// Every statement the store runs goes through Statement, never through string-built SQL.
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace aspectlab::db {

class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Connection;

class Statement {
 public:
  Statement(Connection& c, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, std::nullptr_t);
  Statement& bind(int i, const std::optional<std::string>& v);
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, int v) { return bind(i, std::int64_t{v}); }
  Statement& bind_blob(int i, std::string_view bytes);

  bool step();  // true while a row is available
  void run();   // step to completion, expecting no rows
  void reset();

  std::int64_t int64(int col) const;
  double real(int col) const;
  std::string text(int col) const;
  std::string blob(int col) const;
  bool is_null(int col) const;

 private:
  Connection& c_;
  sqlite3_stmt* s_ = nullptr;
};

class Connection {
 public:
  enum class Mode { ReadWrite, ReadOnly };  // ReadWrite creates the file; ReadOnly is for one thread at a time
  explicit Connection(const std::string& path, Mode mode = Mode::ReadWrite);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Runs each statement of a script (migrations), one prepared statement at a time.
  void execute_script(std::string_view sql);
  std::int64_t last_insert_id() const;
  int changes() const;
  [[noreturn]] void fail(const std::string& what) const;
  sqlite3* handle() { return db_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back if the scope exits by an exception.
class Transaction {
 public:
  explicit Transaction(Connection& c);
  ~Transaction();
  void commit();

 private:
  Connection& c_;
  bool done_ = false;
};

}  // namespace aspectlab::db
