#include "db/value_binding.hpp"

#include <cmath>

namespace demcal::db {

void bind_finite_or_null(Statement& statement, int index, std::optional<double> value) {
  if (value && std::isfinite(*value)) {
    statement.bind_double(index, *value);
  } else {
    statement.bind_null(index);
  }
}

void bind_text_or_null(Statement& statement, int index, const std::string& value) {
  if (value.empty()) {
    statement.bind_null(index);
  } else {
    statement.bind_text(index, value);
  }
}

void bind_json_or_null(Statement& statement, int index, const nlohmann::json& value) {
  if (value.is_null()) {
    statement.bind_null(index);
  } else {
    statement.bind_text(index, value.dump());
  }
}

nlohmann::json column_json(const Statement& statement, int column) {
  if (statement.column_is_null(column)) return nullptr;
  return nlohmann::json::parse(statement.column_text(column));
}

}  // namespace demcal::db
