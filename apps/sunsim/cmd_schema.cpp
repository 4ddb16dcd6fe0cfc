// cmd_schema.cpp — `sunsim schema`: the JSON Schema of the run config (schema/run-config.schema.json, compiled
// into the binary), or with --markdown the config reference generated from it (docs/config-reference.md and the
// README's table are this output: a test checks that they agree).
//
// The reference has one row per key (dotted path, depth-first in the schema's order): type, unit, default,
// allowed range, meaning. The unit and a default the schema cannot hold as a value (the name's) are read from
// the description's trailing sentences "Default: ...." and "Unit: ....", the schema's convention.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "adcs/error.hpp"
#include "commands.hpp"

namespace sunsim {
extern const char* const run_config_schema_json;  // generated from schema/run-config.schema.json

namespace {
using ojson = nlohmann::ordered_json;  // keeps the schema's key order

struct SchemaOptions {
  bool markdown = false;
};

/// Removes the trailing sentence "<tag> ...." from `text` and returns its body (empty when absent).
std::string take_trailing(std::string& text, const std::string& tag) {
  const auto at = text.rfind(tag);
  if (at == std::string::npos) return "";
  std::string body = text.substr(at + tag.size());
  if (!body.empty() && body.back() == '.') body.pop_back();
  text.erase(at);
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return body;
}

std::string table_cell(std::string s) {  // a markdown table cell: | escaped
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string value_text(const ojson& v) {
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + value_text(v[i]);
    return s + "]";
  }
  return v.dump();
}

std::string type_text(const ojson& s) {
  const std::string t = s.value("type", "");
  if (t != "array") return t;
  const std::string n = s.contains("minItems") && s["minItems"] == s.value("maxItems", ojson()) ? s["minItems"].dump() : "";
  return (s.contains("items") ? type_text(s["items"]) : std::string("any")) + "[" + n + "]";
}

std::string range_text(const ojson& s) {
  if (s.contains("enum")) {
    std::string out;
    for (const auto& e : s["enum"]) out += (out.empty() ? "" : ", ") + ("`" + e.dump() + "`");
    return out;
  }
  const std::string t = s.value("type", "");
  if (t == "number" || t == "integer") {
    const bool lo_x = s.contains("exclusiveMinimum"), hi_x = s.contains("exclusiveMaximum");
    const bool has_lo = lo_x || s.contains("minimum"), has_hi = hi_x || s.contains("maximum");
    if (!has_lo && !has_hi) return "";
    const std::string lo = has_lo ? (lo_x ? s["exclusiveMinimum"] : s["minimum"]).dump() : "-inf";
    const std::string hi = has_hi ? (hi_x ? s["exclusiveMaximum"] : s["maximum"]).dump() : "inf";
    return std::string(lo_x || !has_lo ? "(" : "[") + lo + ", " + hi + (hi_x || !has_hi ? ")" : "]");
  }
  if (t == "array" && s.contains("items")) {
    const std::string inner = range_text(s["items"]);
    return inner.empty() ? "" : "each in " + inner;
  }
  if (t == "boolean") return "`true`, `false`";
  if (t == "string" && s.contains("pattern")) return "`" + s["pattern"].get<std::string>() + "`";
  return "";
}

/// The model an alternative of a oneOf stands for (its properties.model.enum[0]), or "".
std::string alternative_model(const ojson& alt) {
  if (!alt.contains("properties") || !alt["properties"].contains("model")) return "";
  return alt["properties"]["model"].value("enum", ojson::array({""}))[0].get<std::string>();
}

/// "required", "required: exactly one of `a` or `b`", with "(when <prefix>model is `m`)" when the alternatives
/// that name `key` stand for one model: the Default cell of a key that a oneOf requires.
std::string one_of_text(const ojson& obj, const std::string& key, const std::string& prefix) {
  std::string model;
  std::vector<const ojson*> same;  // the alternatives of key's model
  for (const auto& alt : obj["oneOf"]) {
    const auto& req = alt.value("required", ojson::array());
    if (std::find(req.begin(), req.end(), key) != req.end()) model = alternative_model(alt);
  }
  for (const auto& alt : obj["oneOf"])
    if (alternative_model(alt) == model) same.push_back(&alt);
  // keys in every alternative of the model are plainly required; the others are alternatives of each other
  auto in = [](const ojson& alt, const std::string& k) {
    const auto& req = alt.value("required", ojson::array());
    return std::find(req.begin(), req.end(), k) != req.end();
  };
  bool in_all = true;
  for (const ojson* a : same) in_all &= in(*a, key);
  std::string text = "required";
  if (!in_all) {
    std::string alts;
    for (const ojson* a : same)
      for (const auto& r : a->value("required", ojson::array())) {
        const std::string k = r.get<std::string>();
        bool everywhere = true;
        for (const ojson* b : same) everywhere &= in(*b, k);
        const std::string item = "`" + k + "`";
        if (!everywhere && alts.find(item) == std::string::npos) alts += (alts.empty() ? "" : " or ") + item;
      }
    text += ": exactly one of " + alts;
  }
  if (!model.empty()) text += " (when `" + prefix + "model` is `\"" + model + "\"`)";
  return text;
}

void rows(const ojson& obj, const std::string& prefix, std::ostringstream& md) {
  std::vector<std::string> required, one_of;
  for (const auto& r : obj.value("required", ojson::array())) required.push_back(r);
  for (const auto& alt : obj.value("oneOf", ojson::array()))
    for (const auto& r : alt.value("required", ojson::array())) one_of.push_back(r);
  auto listed = [](const std::vector<std::string>& v, const std::string& k) {
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  for (const auto& [key, s] : obj.at("properties").items()) {
    const std::string path = prefix + key;
    std::string meaning = s.value("description", "");
    const std::string unit = take_trailing(meaning, "Unit: ");
    const std::string default_note = take_trailing(meaning, "Default: ");
    std::string dflt;
    if (s.contains("default")) {
      dflt = s["default"].is_object() && s["default"].empty() ? "`{}` (all defaults)"
                                                               : "`" + value_text(s["default"]) + "`";
    } else if (listed(required, key)) {
      dflt = "required";
    } else if (listed(one_of, key)) {
      dflt = one_of_text(obj, key, prefix);
    } else {
      dflt = default_note.empty() ? "none (optional)" : default_note;
    }
    md << "| `" << path << "` | " << table_cell(type_text(s)) << " | " << table_cell(unit == "1" ? "—" : unit)
       << " | " << table_cell(dflt) << " | " << table_cell(range_text(s)) << " | " << table_cell(meaning) << " |\n";
    if (s.value("type", "") == "object" && s.contains("properties")) rows(s, path + ".", md);
    if (s.value("type", "") == "array" && s.contains("items") && s["items"].contains("properties"))
      rows(s["items"], path + "[].", md);  // an array of objects: the keys of each element
  }
}

std::string markdown(const ojson& schema) {
  std::ostringstream md;
  md << "<!-- Generated by `sunsim schema --markdown` from schema/run-config.schema.json: edit the schema, then run\n"
        "     `sunsim schema --markdown > docs/config-reference.md` (a test checks that they agree). -->\n"
     << schema.value("description", "") << "\n\n"
     << "Unit `—`: dimensionless. Ranges: `[a, b]` includes its ends, `(a, b]` excludes a. The schema itself: "
        "`sunsim schema` (installed as share/sunsim/run-config.schema.json).\n\n"
     << "| Key | Type | Unit | Default | Allowed | Meaning |\n"
     << "| --- | --- | --- | --- | --- | --- |\n";
  rows(schema, "", md);
  return md.str();
}

void run(const SchemaOptions& o) {
  if (!o.markdown) {
    std::cout << run_config_schema_json;
  } else {
    ojson schema;
    try {
      schema = ojson::parse(run_config_schema_json);
    } catch (const ojson::exception& e) {
      throw adcs::DataError(std::string("the compiled-in config schema is not valid JSON: ") + e.what());
    }
    std::cout << markdown(schema);
  }
  std::cout.flush();
  if (!std::cout) throw adcs::IoError("schema: cannot write to standard output");
}

}  // namespace

void add_schema_command(CLI::App& app, Context& /*ctx*/) {
  auto o = std::make_shared<SchemaOptions>();
  CLI::App* sub = app.add_subcommand("schema", "Print the JSON Schema of the run config (or, with --markdown, "
                                               "the config reference generated from it)");
  sub->add_flag("--markdown", o->markdown, "Print the config reference as a Markdown table instead");
  sub->footer("Output (stdout): JSON Schema draft 2020-12; every object has additionalProperties false, every key\n"
              "its type, unit (in its description), default and allowed range. Conditions between keys (a whole\n"
              "number of control periods, the perigee above the Earth, ...) are in the descriptions and are checked\n"
              "by the loader: `sunsim run --config FILE --print-config` checks a config without running it.\n\n" +
              sub->get_footer());
  sub->callback([o] { run(*o); });
}

}  // namespace sunsim
