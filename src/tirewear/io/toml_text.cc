#include "tirewear/io/toml_text.h"

#include <fmt/format.h>

#include "tirewear/io/errors.h"
#include "tirewear/io/input_file.h"

namespace tirewear::io {

int LineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::string TypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "number";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::array:
      return "list";
    case toml::node_type::table:
      return "table";
    default:
      return "date/time";
  }
}

std::string Quoted(const std::string& s) {
  std::string q = "\"";
  q.append(s).append("\"");
  return q;
}

toml::table ParseToml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, static_cast<int>(e.source().begin.line), "",
                     fmt::format("malformed TOML: {}", SafeToken(e.description(), 200)));
  }
}

std::string ReadScenarioText(const std::string& path, const std::string& key) {
  static constexpr InputFileKind kScenario{"a scenario file (TOML)", "cannot open scenario file",
                                           kTomlFileLimitBytes};
  return ReadInputFile(path, key, kScenario);
}

}  // namespace tirewear::io
