// What a backend of the SQL layer (db/sql.hpp) provides: opening, preparing, stepping and its
// own write-transaction statements. One per backend: db/sqlite_driver.cpp, db/postgres_driver.cpp.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "db/sql.hpp"

namespace aspectlab::db {

class Cursor {
 public:
  virtual ~Cursor() = default;
  virtual void bind_int64(int i, std::int64_t v) = 0;
  virtual void bind_real(int i, double v) = 0;
  virtual void bind_text(int i, std::string_view v) = 0;
  virtual void bind_blob(int i, std::string_view v) = 0;
  // A NULL; of a type where the statement alone does not tell it (PostgreSQL's "? IS NULL").
  enum class NullOf { Unknown, Text, Integer };
  virtual void bind_null(int i, NullOf type) = 0;
  virtual bool step() = 0;
  virtual void reset() = 0;
  virtual std::int64_t int64(int col) const = 0;
  virtual double real(int col) const = 0;
  virtual std::string text(int col) const = 0;
  virtual std::string blob(int col) const = 0;
  virtual bool is_null(int col) const = 0;
};

class Driver {
 public:
  virtual ~Driver() = default;
  virtual Dialect dialect() const = 0;
  virtual std::unique_ptr<Cursor> prepare(std::string_view sql) = 0;
  virtual void execute_script(std::string_view sql) = 0;
  virtual void begin_write() = 0;
  virtual void commit() = 0;
  virtual void rollback() = 0;
};

std::unique_ptr<Driver> open_sqlite(const std::string& path, Connection::Mode mode);
std::unique_ptr<Driver> open_postgres(const std::string& url, Connection::Mode mode);

}  // namespace aspectlab::db
