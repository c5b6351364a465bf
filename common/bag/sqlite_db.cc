#include "common/bag/sqlite_db.h"

#include <sqlite3.h>

#include <cctype>
#include <string>
#include <utility>

namespace mocam::bag::internal {

namespace {

// "file:" URI of `file` with `?immutable=1` (sqlite.org/uri.html): every byte that is not
// unreserved or '/' percent-encoded.
std::string ImmutableUri(const std::filesystem::path& file) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const char c : std::filesystem::absolute(file).string()) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) != 0 || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += c;
    } else {
      uri += '%';
      uri += kHex[u >> 4];
      uri += kHex[u & 15];
    }
  }
  return uri + "?immutable=1";
}

}  // namespace

Database::Database(const std::filesystem::path& file, Mode mode) : file_(file) {
  int rc = SQLITE_OK;
  if (mode == Mode::kImmutable) {
    rc = sqlite3_open_v2(ImmutableUri(file).c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI,
                         nullptr);
  } else {
    const int flags =
        mode == Mode::kCreate ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
    rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
  }
  if (rc != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError(file_.string() + ": cannot open the database: " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
}

Database::~Database() { sqlite3_close_v2(db_); }

void Database::Fail(const std::string& what) const {
  throw BagError(file_.string() + ": " + what + ": " + sqlite3_errmsg(db_));
}

void Database::Exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw BagError(file_.string() + ": " + sql + ": " + message);
  }
}

Statement Database::Prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    Fail(sql);
  }
  return Statement(*this, stmt, sql);
}

bool Database::TableExists(const std::string& table) {
  Statement s = Prepare("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?;");
  s.Bind(1, table);
  return s.Step();
}

std::vector<std::string> Database::Columns(const std::string& table) {
  Statement s = Prepare("PRAGMA table_info(" + table + ");");
  std::vector<std::string> columns;
  while (s.Step()) columns.push_back(s.ColumnText(1));
  return columns;
}

int Database::ErrorCode() const { return sqlite3_errcode(db_) & 0xff; }

std::string Database::ErrorMessage() const { return sqlite3_errmsg(db_); }

bool Database::LastErrorWasNotADatabase() const { return ErrorCode() == SQLITE_NOTADB; }

std::int64_t Database::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }

Statement::Statement(Database& db, sqlite3_stmt* stmt, std::string sql)
    : db_(&db), stmt_(stmt), sql_(std::move(sql)) {}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)), sql_(std::move(other.sql_)) {}

void Statement::Bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) db_->Fail(sql_);
}

void Statement::Bind(int index, const std::string& value) {
  if (sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK) {
    db_->Fail(sql_);
  }
}

void Statement::BindBlob(int index, const void* data, std::size_t size) {
  // SQLite stores an empty blob as NULL unless given a non-null pointer.
  static const char kEmpty = 0;
  if (sqlite3_bind_blob64(stmt_, index, size == 0 ? &kEmpty : data,
                          static_cast<sqlite3_uint64>(size), SQLITE_STATIC) != SQLITE_OK) {
    db_->Fail(sql_);
  }
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->Fail(sql_);
}

void Statement::Run() {
  while (Step()) {
  }
  Reset();
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::IsNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

bool Statement::IsInteger(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_INTEGER;
}

std::int64_t Statement::ColumnInt(int column) const { return sqlite3_column_int64(stmt_, column); }

std::string Statement::ColumnText(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

void Statement::ColumnBlob(int column, std::vector<std::uint8_t>& out) const {
  const void* blob = sqlite3_column_blob(stmt_, column);
  const auto size = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column));
  const auto* bytes = static_cast<const std::uint8_t*>(blob);
  out.assign(bytes, bytes == nullptr ? bytes : bytes + size);
}

}  // namespace mocam::bag::internal
