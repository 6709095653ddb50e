#pragma once
// The case file's tables of single keys ([physics], [discretisation], [scheme], [wall], [time],
// [domain], [guard], [outcome], [steady] and the top-level name and description), read in one
// order by one set of functions. The same calls read a case (input/case_file.cpp), document its
// keys for `nappe keys`, and, with a Reader that writes back, write the resolved case.toml
// (input/resolved_toml.cpp): a key of these tables is declared once, here.
#include <string>

#include <toml++/toml.h>

#include "input/case_reader.hpp"
#include "model/case.hpp"

namespace nappe::case_reader {

// root[key] as a table (an empty one when absent); CaseError when it is not a table.
const toml::table& sub_table(Reader& r, const toml::table& root, const std::string& key);

// name, description, [physics], [discretisation], [scheme], [wall], [time], [domain], [guard], [outcome].
void read_scalar_tables(Reader& r, const toml::table& root, Case& c);

// [steady] (its metrics, an array of names, are read here but written by the caller).
void read_steady(Reader& r, const toml::table& root, Case& c);

}  // namespace nappe::case_reader
