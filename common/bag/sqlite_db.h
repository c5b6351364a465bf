#pragma once

/// @file
/// A thin RAII layer over the SQLite C API for the bag reader and writer: every failure is a
/// BagError that names the database file and SQLite's own message.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/bag/bag.h"

struct sqlite3;
struct sqlite3_stmt;

namespace mocam::bag::internal {

class Statement;

class Database {
 public:
  /// kImmutable: read-only, and SQLite may assume nobody changes the file (no lock, no -shm).
  enum class Mode { kCreate, kReadOnly, kImmutable };
  /// Throws BagError if the file cannot be opened (kReadOnly: also if it does not exist).
  Database(const std::filesystem::path& file, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void Exec(const std::string& sql);
  Statement Prepare(const std::string& sql);
  bool TableExists(const std::string& table);
  /// The column names of `table` (PRAGMA table_info), empty if it does not exist.
  std::vector<std::string> Columns(const std::string& table);
  std::int64_t LastInsertId() const;

  const std::filesystem::path& file() const { return file_; }
  /// SQLite's primary result code and message of the last failed call.
  int ErrorCode() const;
  std::string ErrorMessage() const;
  /// Whether the last failure was SQLITE_NOTADB (the file is not an SQLite database).
  bool LastErrorWasNotADatabase() const;
  /// BagError "<file>: <what>: <sqlite message>".
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, sqlite3_stmt* stmt, std::string sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  /// Parameters are 1-based, as in SQLite.
  void Bind(int index, std::int64_t value);
  void Bind(int index, const std::string& value);
  void BindBlob(int index, const void* data, std::size_t size);
  /// Steps once: true while a row is available.
  bool Step();
  /// Steps to completion and resets, for statements without rows.
  void Run();
  void Reset();

  /// Columns are 0-based. ColumnText of NULL is "".
  bool IsNull(int column) const;
  bool IsInteger(int column) const;
  std::int64_t ColumnInt(int column) const;
  std::string ColumnText(int column) const;
  void ColumnBlob(int column, std::vector<std::uint8_t>& out) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_;
  std::string sql_;
};

}  // namespace mocam::bag::internal
