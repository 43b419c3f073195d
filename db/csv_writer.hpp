#pragma once
// RFC 4180 CSV from any SQL query, for spreadsheets and pandas. The parameters column holds JSON
// objects full of commas and quotes, so quoting has to be right or every row shifts.
#include <string>
#include <string_view>

#include "db/sqlite_handle.hpp"

namespace demcal::db {

// A field as it appears in the file: quoted, with inner quotes doubled, when it contains a
// comma, a quote, a line break or leading/trailing spaces; otherwise verbatim.
std::string csv_field(std::string_view text);

// Runs `sql` and writes a header row of column names, then one row per result row. NULL is an
// empty field and reals are written with the shortest text that reads back to the same double.
// Rows end in "\r\n" as RFC 4180 says. The file is written beside its final name and renamed
// into place, so a reader never sees half a file.
void write_query_csv(Connection& connection, const std::string& sql, const std::string& file);

}  // namespace demcal::db
