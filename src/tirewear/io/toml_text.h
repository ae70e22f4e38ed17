#pragma once
// Helpers shared by the TOML readers (io/scenario_file.h and io/sweep_file.h): where a node
// stands, what type it is in words, and parsing or reading a TOML text with errors as
// InputError. Messages are the readers' own: they are part of what the tests check.

#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace tirewear::io {

/// The line (from 1) on which node `n` starts in its file.
int LineOf(const toml::node& n);

/// The type of `n` as the error messages name it: "string", "integer", "number", "boolean",
/// "list", "table" or "date/time".
std::string TypeName(const toml::node& n);

/// `s` in double quotes, as written (no escaping): "\"" + s + "\"".
std::string Quoted(const std::string& s);

/// Parses `text` as TOML; a syntax error throws InputError(source, its line, "",
/// "malformed TOML: ..."). toml++'s description keeps its words, but any control or non-ASCII
/// byte it quotes from the text is escaped (io::SafeToken) and it is cut to 200 bytes.
toml::table ParseToml(std::string_view text, const std::string& source);

/// The contents of the scenario (or sweep) file at `path`, read by io::ReadInputFile (a
/// regular file of at most kTomlFileLimitBytes); `key` names the key that named the file
/// ("sweep.base"), "" for a file named on the command line. Throws InputError "cannot open
/// scenario file" when there is no such file, and ReadInputFile's errors otherwise.
std::string ReadScenarioText(const std::string& path, const std::string& key = "");

}  // namespace tirewear::io
