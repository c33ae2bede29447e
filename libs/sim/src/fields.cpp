#include "fields.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace landsim::sim {

Fields::Fields(YAML::Node node, std::string file, std::string path, int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      line_(line > 0 ? line : node_.Mark().line + 1) {
  if (!node_.IsMap()) throw error_here("expected a mapping of fields");
}

int Fields::line_of(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.as<std::string>() == key) return it->first.Mark().line >= 0 ? it->first.Mark().line + 1 : line_;
  return line_;  // a key not in the file (missing, or made by an override: scenario_overrides.hpp) at its mapping's line
}

InputError Fields::error(const std::string& key, const std::string& message) const {
  return {file_, line_of(key), field(key), message};
}

InputError Fields::error_here(const std::string& message) const {
  return {file_, line_, path_.empty() ? "(top level)" : path_, message};
}

bool Fields::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node Fields::get(const std::string& key) {
  used_.insert(key);
  YAML::Node n = std::as_const(node_)[key];
  if (!n) throw error(key, "missing");
  return n;
}

double Fields::quantity(const std::string& key, Dimension d) {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) throw error(key, "expected " + std::string(dimension_name(d)));
  const Parsed p = parse_quantity(n.Scalar(), d);
  if (!p.value) throw error(key, p.error);
  return *p.value;
}

double Fields::quantity_or(const std::string& key, Dimension d, double fallback) {
  used_.insert(key);
  return has(key) ? quantity(key, d) : fallback;
}

double Fields::positive(const std::string& key, Dimension d) {
  const double v = quantity(key, d);
  if (!(v > 0)) throw error(key, "must be positive, got " + std::as_const(node_)[key].Scalar());
  return v;
}

std::string Fields::text(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) throw error(key, "expected a word or a path");
  return n.Scalar();
}

std::string Fields::text_or(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  return has(key) ? text(key) : fallback;
}

bool Fields::flag_or(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const std::string v = text(key);
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  throw error(key, "expected true or false, got '" + v + "'");
}

std::string Fields::choice(const std::string& key, const std::vector<std::string>& allowed,
                           const std::string& fallback) {
  const std::string v = text_or(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw error(key, "'" + v + "' is not one of: " + list);
}

std::string Fields::path(const std::string& key) {
  std::filesystem::path p(text(key));
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return p.lexically_normal().string();
}

std::string Fields::file_text(const std::string& key, const std::string& path) const {
  try {
    return read_text(path);
  } catch (const std::runtime_error& e) {
    throw error(key, "'" + path + "' " + e.what());
  }
}

Fields Fields::child(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsMap()) throw error(key, "expected a mapping of fields");
  return {n, file_, field(key), line_of(key)};
}

std::vector<Fields> Fields::list(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) throw error(key, "expected a list");
  std::vector<Fields> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) throw InputError(file_, n[i].Mark().line + 1, field(key) + "[" + std::to_string(i) + "]",
                                        "expected a mapping of fields");
    out.emplace_back(n[i], file_, field(key) + "[" + std::to_string(i) + "]", n[i].Mark().line + 1);
  }
  return out;
}

std::vector<std::string> Fields::list_of_words(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) throw error(key, "expected a list, e.g. [a, b]");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) throw InputError(file_, n[i].Mark().line + 1, field(key) + "[" + std::to_string(i) + "]",
                                           "expected a word or a number");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<double> Fields::list_of_numbers(const std::string& key) {
  std::vector<double> out;
  const auto words = list_of_words(key);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const Parsed p = parse_quantity(words[i], Dimension::kNone);
    if (!p.value) throw InputError(file_, line_of(key), field(key) + "[" + std::to_string(i) + "]", p.error);
    out.push_back(*p.value);
  }
  return out;
}

std::vector<std::string> Fields::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

void Fields::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!used_.count(key)) throw InputError(file_, line_of(key), field(key), "unknown key");
  }
}

namespace {

// The first byte offset in `s` that does not start a valid UTF-8 sequence (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos.
std::size_t invalid_utf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    const std::size_t n = (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : 0;  // continuation bytes
    if (n == 0 || i + n >= s.size()) return i;
    std::uint32_t code = c & (0x3Fu >> n);
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b >> 6) != 0x2) return i;
      code = (code << 6) | (b & 0x3Fu);
    }
    static constexpr std::uint32_t kLowest[] = {0, 0x80, 0x800, 0x10000};
    if (code < kLowest[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += n + 1;
  }
  return std::string::npos;
}

// What yaml-cpp's tree hides (docs/architecture.md "Behaviour under trouble": refused, never guessed): a key given
// twice in one mapping (yaml-cpp keeps both and a lookup finds the first), a key that is not a plain word, text that is
// not UTF-8 — found on the parser's events, which see every key once (an alias is not expanded, so no cycle and no
// blow-up), each with its line and the field's path as Fields names it.
class KeyCheck : public YAML::EventHandler {
 public:
  explicit KeyCheck(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    leaf(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  struct Level {
    bool map;
    std::string path;
    std::set<std::string> keys;
    std::string key;        // the current value's key (map)
    bool at_key = true;     // the next node is a key (map)
    std::size_t index = 0;  // the next item's index (sequence)
  };

  std::string child_path() const {
    if (levels_.empty()) return "";
    const Level& l = levels_.back();
    if (l.map) return l.path.empty() ? l.key : l.path + "." + l.key;
    return l.path + "[" + std::to_string(l.index) + "]";
  }
  // A key, or a value (a scalar, null or alias here; a container at its end) done.
  bool key_position() const { return !levels_.empty() && levels_.back().map && levels_.back().at_key; }
  void value_done() {
    if (levels_.empty()) return;
    Level& l = levels_.back();
    if (l.map) l.at_key = true;
    else ++l.index;
  }
  InputError error(const YAML::Mark& mark, const std::string& field, const std::string& message) const {
    return {file_, mark.line + 1, field.empty() ? "(top level)" : field, message};
  }
  void leaf(const YAML::Mark& mark, const std::string* scalar) {
    if (key_position()) {
      Level& l = levels_.back();
      if (!scalar) throw error(mark, l.path, "a key must be a word (not null or an alias)");
      l.key = *scalar;
      if (invalid_utf8(*scalar) != std::string::npos) throw error(mark, child_path(), "key is not UTF-8 text");
      if (!l.keys.insert(*scalar).second) throw error(mark, child_path(), "given twice in the same mapping");
      l.at_key = false;
      return;
    }
    if (scalar && invalid_utf8(*scalar) != std::string::npos)
      throw error(mark, child_path(), "is not UTF-8 text (a YAML file must be UTF-8)");
    value_done();
  }
  void open(const YAML::Mark& mark, bool map) {
    if (key_position()) throw error(mark, levels_.back().path, "a key must be a word (not a list or a mapping)");
    levels_.push_back({map, child_path(), {}, {}, true, 0});
  }
  void close() {
    levels_.pop_back();
    value_done();
  }

  std::string file_;
  std::vector<Level> levels_;
};

}  // namespace

std::string read_text(const std::string& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw std::runtime_error("does not exist");
  if (std::filesystem::is_directory(status)) throw std::runtime_error("is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw std::runtime_error("cannot be read");
  return text.str();
}

Fields parse_yaml(const std::string& text, const std::string& file) {
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    KeyCheck check(file);
    parser.HandleNextDocument(check);
    return {YAML::Load(text), file, "", 1};
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "(syntax)", e.msg);
  }
}

Fields load_yaml(const std::string& file) {
  try {
    return parse_yaml(read_text(file), file);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(file, 0, "(file)", e.what());
  }
}

}  // namespace landsim::sim
