#include "fields.hpp"

#include <fstream>
#include <utility>

namespace landsim::sim {

Fields::Fields(YAML::Node node, std::string file, std::string path, int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      line_(line > 0 ? line : node_.Mark().line + 1) {
  if (!node_.IsMap()) throw error_here("expected a mapping of fields");
}

int Fields::line_of(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.as<std::string>() == key) return it->first.Mark().line + 1;
  return line_;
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

std::vector<std::string> Fields::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

void Fields::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!used_.count(key)) throw InputError(file_, it->first.Mark().line + 1, field(key), "unknown key");
  }
}

Fields load_yaml(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, "(file)", "cannot be opened");
  try {
    return {YAML::Load(in), file, "", 1};
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "(syntax)", e.msg);
  }
}

}  // namespace landsim::sim
