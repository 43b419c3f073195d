#include "db/csv_writer.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace demcal::db {

namespace {

std::string format_real(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string field_of(const Statement& row, int column) {
  switch (row.column_type(column)) {
    case ColumnType::null: return {};
    case ColumnType::integer: return std::to_string(row.column_int64(column));
    case ColumnType::real: return format_real(row.column_double(column));
    case ColumnType::text:
    case ColumnType::blob: return csv_field(row.column_text(column));
  }
  return {};
}

}  // namespace

std::string csv_field(std::string_view text) {
  const bool needs_quotes =
      text.find_first_of(",\"\r\n") != std::string_view::npos ||
      (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!needs_quotes) return std::string(text);
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

void write_query_csv(Connection& connection, const std::string& sql, const std::string& file) {
  const std::string temporary = file + ".partial";
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw DbError(connection.file(), "cannot write " + temporary);
    Statement select = connection.prepare(sql);
    const int columns = select.column_count();
    for (int c = 0; c < columns; ++c) {
      if (c > 0) out << ',';
      out << csv_field(select.column_name(c));
    }
    out << "\r\n";
    while (select.step()) {
      for (int c = 0; c < columns; ++c) {
        if (c > 0) out << ',';
        out << field_of(select, c);
      }
      out << "\r\n";
    }
    out.flush();
    if (!out) throw DbError(connection.file(), "cannot write " + temporary);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    throw DbError(connection.file(),
                  "cannot rename " + temporary + " to " + file + ": " + ec.message());
  }
}

}  // namespace demcal::db
