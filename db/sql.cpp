#include "db/sql.hpp"

#include "db/sql_driver.hpp"

namespace aspectlab::db {

bool is_postgres_url(std::string_view location) {
  return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

std::string printable_location(std::string_view location) {
  std::string s(location);
  if (!is_postgres_url(s)) return s;
  const auto scheme_end = s.find("://") + 3;
  const auto at = s.find('@', scheme_end);
  if (at == std::string::npos) return s;
  const auto colon = s.find(':', scheme_end);
  if (colon != std::string::npos && colon < at) s.replace(colon + 1, at - colon - 1, "***");
  return s;
}

Connection::Connection(const std::string& location, Mode mode)
    : driver_(is_postgres_url(location) ? open_postgres(location, mode) : open_sqlite(location, mode)) {}
Connection::~Connection() = default;
Dialect Connection::dialect() const { return driver_->dialect(); }
void Connection::execute_script(std::string_view sql) { driver_->execute_script(sql); }

Statement::Statement(Connection& c, std::string_view sql) : cursor_(c.driver().prepare(sql)) {}
Statement::~Statement() = default;

Statement& Statement::bind(int i, std::int64_t v) {
  cursor_->bind_int64(i, v);
  return *this;
}
Statement& Statement::bind(int i, double v) {
  cursor_->bind_real(i, v);
  return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
  cursor_->bind_text(i, v);
  return *this;
}
Statement& Statement::bind_blob(int i, std::string_view v) {
  cursor_->bind_blob(i, v);
  return *this;
}
Statement& Statement::bind(int i, std::nullptr_t) {
  cursor_->bind_null(i, Cursor::NullOf::Unknown);
  return *this;
}
Statement& Statement::bind(int i, const std::optional<std::string>& v) {
  if (v) return bind(i, std::string_view(*v));
  cursor_->bind_null(i, Cursor::NullOf::Text);
  return *this;
}
Statement& Statement::bind(int i, const std::optional<std::int64_t>& v) {
  if (v) return bind(i, *v);
  cursor_->bind_null(i, Cursor::NullOf::Integer);
  return *this;
}

bool Statement::step() { return cursor_->step(); }
void Statement::run() {
  while (step()) {}
}
void Statement::reset() { cursor_->reset(); }
std::int64_t Statement::returning_id() {
  if (!step()) throw DbError("INSERT ... RETURNING gave no row");
  const std::int64_t id = int64(0);
  run();
  return id;
}

std::int64_t Statement::int64(int col) const { return cursor_->int64(col); }
double Statement::real(int col) const { return cursor_->real(col); }
bool Statement::is_null(int col) const { return cursor_->is_null(col); }
std::string Statement::text(int col) const { return cursor_->text(col); }
std::string Statement::blob(int col) const { return cursor_->blob(col); }

Transaction::Transaction(Connection& c) : c_(c) { c_.driver().begin_write(); }
Transaction::~Transaction() {
  if (!done_) {
    try {
      c_.driver().rollback();
    } catch (...) {}
  }
}
void Transaction::commit() {
  c_.driver().commit();
  done_ = true;
}

}  // namespace aspectlab::db
