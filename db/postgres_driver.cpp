// The PostgreSQL backend of the SQL layer (db/sql_driver.hpp), over libpq. Statements are sent
// with their parameters apart from the text (PQexecParams), the store's `?`/`?N` placeholders
// turned into `$N`; values come back as text (bytea as hex, decoded).
#include <libpq-fe.h>

#include <cstdlib>
#include <vector>

#include "db/sql_driver.hpp"

namespace aspectlab::db {
namespace {

// The one write lock of a store (Transaction): a key of PostgreSQL's advisory locks, "aspectlb".
constexpr long long kWriteLockKey = 0x6173706563746c62LL;

// Type oids of what is bound (pg_type.h): the server then needs no guess.
constexpr Oid kInt8 = 20, kText = 25, kFloat8 = 701, kBytea = 17;

std::string with_dollar_placeholders(std::string_view sql) {
  std::string out;
  out.reserve(sql.size() + 8);
  int next = 0;
  char quote = 0;
  for (std::size_t i = 0; i < sql.size(); ++i) {
    const char c = sql[i];
    if (quote) {
      if (c == quote) quote = 0;
      out += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      out += c;
    } else if (c == '?') {
      std::size_t j = i + 1;
      while (j < sql.size() && sql[j] >= '0' && sql[j] <= '9') ++j;
      out += '$';
      out += j > i + 1 ? std::string(sql.substr(i + 1, j - i - 1)) : std::to_string(++next);
      i = j - 1;
    } else {
      out += c;
    }
  }
  return out;
}

class PostgresDriver;

class PostgresCursor final : public Cursor {
 public:
  PostgresCursor(PostgresDriver& d, std::string_view sql) : d_(d), sql_(with_dollar_placeholders(sql)) {}
  ~PostgresCursor() override { clear(); }

  void bind_int64(int i, std::int64_t v) override { set(i, std::to_string(v), kInt8, 0); }
  void bind_real(int i, double v) override {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    set(i, buf, kFloat8, 0);
  }
  void bind_text(int i, std::string_view v) override { set(i, std::string(v), kText, 0); }
  void bind_blob(int i, std::string_view v) override { set(i, std::string(v), kBytea, 1); }
  void bind_null(int i, NullOf type) override {
    slot(i);
    params_[std::size_t(i - 1)] = Param{std::nullopt,
                                        type == NullOf::Text      ? kText
                                        : type == NullOf::Integer ? kInt8
                                                                  : Oid{0},
                                        0};
  }
  bool step() override;
  void reset() override {
    clear();
    params_.clear();
  }
  std::int64_t int64(int col) const override { return std::strtoll(PQgetvalue(result_, row_, col), nullptr, 10); }
  double real(int col) const override { return std::strtod(PQgetvalue(result_, row_, col), nullptr); }
  bool is_null(int col) const override { return PQgetisnull(result_, row_, col) != 0; }
  std::string text(int col) const override {
    return std::string(PQgetvalue(result_, row_, col), std::size_t(PQgetlength(result_, row_, col)));
  }
  std::string blob(int col) const override {
    std::size_t n = 0;
    unsigned char* bytes = PQunescapeBytea(reinterpret_cast<const unsigned char*>(PQgetvalue(result_, row_, col)), &n);
    if (!bytes) throw DbError("PostgreSQL: a bytea value did not decode");
    std::string out(reinterpret_cast<const char*>(bytes), n);
    PQfreemem(bytes);
    return out;
  }

 private:
  struct Param {
    std::optional<std::string> value;
    Oid type = 0;
    int format = 0;  // 0 text, 1 binary
  };
  void slot(int i) {
    if (i < 1) throw DbError("PostgreSQL: parameter index " + std::to_string(i) + " is below 1");
    if (params_.size() < std::size_t(i)) params_.resize(std::size_t(i));
  }
  void set(int i, std::string v, Oid type, int format) {
    slot(i);
    params_[std::size_t(i - 1)] = Param{std::move(v), type, format};
  }
  void clear() {
    if (result_) PQclear(result_);
    result_ = nullptr;
    row_ = -1;
  }

  PostgresDriver& d_;
  std::string sql_;
  std::vector<Param> params_;
  PGresult* result_ = nullptr;
  int row_ = -1;
};

class PostgresDriver final : public Driver {
 public:
  PostgresDriver(const std::string& url, Connection::Mode mode) : where_(printable_location(url)) {
    pg_ = PQconnectdb(url.c_str());
    if (!pg_ || PQstatus(pg_) != CONNECTION_OK) {
      const std::string msg = pg_ ? PQerrorMessage(pg_) : "out of memory";
      PQfinish(pg_);
      pg_ = nullptr;
      throw DbError(where_ + ": cannot connect: " + trimmed(msg));
    }
    PQsetNoticeProcessor(
        pg_, [](void*, const char*) {}, nullptr);  // "relation exists, skipping" and the like
    execute_script("SET client_encoding = 'UTF8'");
    if (mode == Connection::Mode::ReadOnly) execute_script("SET default_transaction_read_only = on");
  }
  ~PostgresDriver() override { PQfinish(pg_); }

  Dialect dialect() const override { return Dialect::Postgres; }
  std::unique_ptr<Cursor> prepare(std::string_view sql) override {
    return std::make_unique<PostgresCursor>(*this, sql);
  }
  void execute_script(std::string_view sql) override {
    PGresult* r = PQexec(pg_, std::string(sql).c_str());
    const ExecStatusType s = PQresultStatus(r);
    const std::string error = s == PGRES_COMMAND_OK || s == PGRES_TUPLES_OK ? "" : PQresultErrorMessage(r);
    PQclear(r);
    if (!error.empty()) fail("execute '" + std::string(sql.substr(0, 60)) + "'", error);
  }
  void begin_write() override {
    execute_script("BEGIN");
    execute_script("SELECT pg_advisory_xact_lock(" + std::to_string(kWriteLockKey) + ")");
  }
  void commit() override { execute_script("COMMIT"); }
  void rollback() override { execute_script("ROLLBACK"); }

  PGresult* exec(const std::string& sql, int n, const Oid* types, const char* const* values, const int* lengths,
                 const int* formats) {
    return PQexecParams(pg_, sql.c_str(), n, types, values, lengths, formats, 0);
  }
  [[noreturn]] void fail(const std::string& what, const std::string& error) const {
    throw DbError(where_ + ": " + what + ": " + trimmed(error));
  }

 private:
  static std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }
  PGconn* pg_ = nullptr;
  std::string where_;
};

bool PostgresCursor::step() {
  if (!result_) {
    std::vector<Oid> types;
    std::vector<const char*> values;
    std::vector<int> lengths, formats;
    for (const Param& p : params_) {
      types.push_back(p.type);
      values.push_back(p.value ? p.value->data() : nullptr);
      lengths.push_back(p.value ? int(p.value->size()) : 0);
      formats.push_back(p.format);
    }
    result_ = d_.exec(sql_, int(params_.size()), types.data(), values.data(), lengths.data(), formats.data());
    const ExecStatusType s = PQresultStatus(result_);
    if (s != PGRES_COMMAND_OK && s != PGRES_TUPLES_OK) {
      const std::string error = PQresultErrorMessage(result_);
      clear();
      d_.fail("run '" + sql_.substr(0, 60) + "'", error);
    }
    row_ = -1;
  }
  ++row_;
  return row_ < PQntuples(result_);
}

}  // namespace

std::unique_ptr<Driver> open_postgres(const std::string& url, Connection::Mode mode) {
  return std::make_unique<PostgresDriver>(url, mode);
}

}  // namespace aspectlab::db
