#pragma once
// How demcal's C++ values map onto SQL values, in one place so every write agrees: non-finite
// reals and empty optional text become NULL rather than NaN/Inf or "".
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "db/sqlite_handle.hpp"

namespace demcal::db {

// NaN, +Inf and -Inf are stored as NULL: SQLite would silently turn NaN into NULL but keep
// infinities, and a CSV or mean over "inf" misleads analysis. Being explicit treats them alike.
void bind_finite_or_null(Statement& statement, int index, std::optional<double> value);

// Empty text is stored as NULL (reason, worker, scene: "not given").
void bind_text_or_null(Statement& statement, int index, const std::string& value);

// JSON null is stored as SQL NULL; anything else as compact JSON text.
void bind_json_or_null(Statement& statement, int index, const nlohmann::json& value);

// Parses a JSON column; SQL NULL reads back as JSON null.
nlohmann::json column_json(const Statement& statement, int column);

}  // namespace demcal::db
