# The SQLite results store: schema, migrations, writes, ranking, queries.
file(GLOB_RECURSE DEMCAL_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DEMCAL_DB_SOURCES)
  add_library(demcal_db STATIC ${DEMCAL_DB_SOURCES})
  target_include_directories(demcal_db PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(demcal_db PUBLIC SQLite::SQLite3 nlohmann_json::nlohmann_json)
endif()
