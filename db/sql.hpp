// The store's SQL layer: a connection, prepared statements with typed binding, and write
// transactions, over either backend (docs/architecture.md, "Store"):
//   - SQLite: a file path ("var/aspectlab.db"), the embedded default for one machine;
//   - PostgreSQL: a URL ("postgresql://user@host:port/db"), for many processes on many hosts.
// SQL is written once for both: `?` or `?N` placeholders, `INSERT ... RETURNING id`,
// `ON CONFLICT DO NOTHING`. What differs (DDL, pragmas, how a write transaction takes its
// lock) is the driver's (db/sql_driver.hpp). Every statement the store runs goes through
// Statement, never through string-built SQL.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace aspectlab::db {

class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Dialect { Sqlite, Postgres };

// Whether a --db value names a PostgreSQL database (postgresql:// or postgres://) or a file.
bool is_postgres_url(std::string_view location);
// The location as it may be printed: a URL's password replaced by "***".
std::string printable_location(std::string_view location);

class Driver;
class Cursor;

class Connection {
 public:
  enum class Mode { ReadWrite, ReadOnly };  // ReadWrite creates an SQLite file; ReadOnly is for one thread at a time
  explicit Connection(const std::string& location, Mode mode = Mode::ReadWrite);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  Dialect dialect() const;
  // Runs each statement of a script (migrations).
  void execute_script(std::string_view sql);
  Driver& driver() { return *driver_; }

 private:
  std::unique_ptr<Driver> driver_;
};

class Statement {
 public:
  Statement(Connection& c, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, std::nullptr_t);  // optional<> NULLs carry their type; prefer them
  Statement& bind(int i, const std::optional<std::string>& v);
  Statement& bind(int i, const std::optional<std::int64_t>& v);
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, int v) { return bind(i, std::int64_t{v}); }
  Statement& bind_blob(int i, std::string_view bytes);

  bool step();  // true while a row is available
  void run();   // step to completion
  void reset();
  // Steps an INSERT ... RETURNING id and gives the id.
  std::int64_t returning_id();

  std::int64_t int64(int col) const;
  double real(int col) const;
  std::string text(int col) const;
  std::string blob(int col) const;
  bool is_null(int col) const;

 private:
  std::unique_ptr<Cursor> cursor_;
};

// A write transaction, rolled back if the scope exits by an exception. It holds the store's one
// write lock until it ends (SQLite: BEGIN IMMEDIATE; PostgreSQL: a transaction-scoped advisory
// lock), so read-then-write sequences (the next model version, a shard's claim) are atomic
// across processes on either backend.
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
