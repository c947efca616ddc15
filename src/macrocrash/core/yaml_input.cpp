// Located YAML reading; see yaml_input.hpp.
#include "macrocrash/core/yaml_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace macrocrash::yaml_input {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string scalar_text(const YAML::Node& n) {
  return n.IsScalar() ? n.Scalar() : std::string(n.IsSequence() ? "a list" : "a map");
}

}  // namespace

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

YAML::Node load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError{path, 0, 0, "", "is a directory, not a file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError{path, 0, 0, "", "cannot open the file"};
  // Read at most that much: a device (/dev/zero) or a huge file is no model, and reading it
  // whole took all the memory there was.
  constexpr std::size_t kLargestFile = 64 << 20;
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, std::size_t(in.gcount()));
    if (text.size() > kLargestFile)
      throw InputError{path, 0, 0, "",
                       "the file is larger than 64 MB: not a model or section file"};
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError{path, 0, 0, "", "the file is empty"};
  for (unsigned char c : text)
    if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t'))
      throw InputError{path, 0, 0, "", "the file is not text (binary data)"};
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1)
      throw InputError{path, docs[1].Mark().line + 1, docs[1].Mark().column + 1, "",
                       "more than one YAML document ('---'); a file holds one"};
    YAML::Node root = docs.empty() ? YAML::Node() : docs[0];
    if (!root.IsMap()) throw InputError{path, 1, 1, "", "expected a map of keys at the top level"};
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError{path, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg};
  }
}

const std::string& Reader::file_of(const std::string& key) const {
  const auto it = file_of_.find(key.substr(0, key.find_first_of(".[")));
  return it == file_of_.end() ? file_ : it->second;
}

void Reader::fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  // A node made by the program (the map an include merges) has no place in a file: the file's
  // start names it then.
  int line = 1, col = 1;
  if (at.IsDefined() && at.Mark().line >= 0) {
    line = at.Mark().line + 1;
    col = at.Mark().column + 1;
  }
  throw InputError{file_of(key), line, col, key, message};
}

void Reader::reject_duplicate_keys(const YAML::Node& node, const std::string& key) const {
  // yaml-cpp keeps one of two equal keys silently; YAML forbids them.
  std::vector<std::string> seen;
  for (const auto& kv : node) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
      fail(kv.first, key.empty() ? k : key + "." + k, "duplicate key");
    seen.push_back(k);
  }
}

void Reader::expect_map(const YAML::Node& node, const std::string& key,
                        const std::vector<std::string_view>& allowed) const {
  if (!node.IsMap()) fail(node, key, "expected a map, got " + scalar_text(node));
  std::vector<std::string> names(allowed.begin(), allowed.end());
  reject_duplicate_keys(node, key);
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    if (std::find(names.begin(), names.end(), k) != names.end()) continue;
    const std::string hint = closest(k, names);
    std::string msg = "unknown key";
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    fail(kv.first, key.empty() ? k : key + "." + k, msg);
  }
}

const YAML::Node Reader::require(const YAML::Node& map, const std::string& parent,
                                 const std::string& key) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull())
    fail(map, parent.empty() ? key : parent + "." + key, "required key is missing");
  return n;
}

double Reader::quantity(const YAML::Node& node, const std::string& key,
                        units::Dimension dim) const {
  if (!node.IsScalar())
    fail(node, key, "expected a number with an optional unit, got " + scalar_text(node));
  try {
    return units::parse_as(node.Scalar(), dim);
  } catch (const units::UnitError& e) {
    fail(node, key, e.message);
  }
}

double Reader::positive(const YAML::Node& node, const std::string& key, units::Dimension dim,
                        double upper_bound) const {
  const double v = quantity(node, key, dim);
  if (!(v > 0)) fail(node, key, "must be positive, got '" + node.Scalar() + "'");
  if (v > upper_bound)
    fail(node, key,
         fmt::format("'{}' is implausibly large (above {:g} {})", node.Scalar(), upper_bound,
                     units::internal_unit_name(dim)));
  return v;
}

std::optional<double> Reader::optional_positive(const YAML::Node& map, const std::string& parent,
                                                const std::string& key, units::Dimension dim,
                                                double upper_bound) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  return positive(n, parent + "." + key, dim, upper_bound);
}

int Reader::integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
  const double v = quantity(node, key, units::kDimensionless);
  if (v != std::floor(v)) fail(node, key, "expected a whole number, got '" + node.Scalar() + "'");
  if (v < lo || v > hi)
    fail(node, key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return int(v);
}

bool Reader::boolean(const YAML::Node& node, const std::string& key) const {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "yes") return true;
    if (s == "false" || s == "no") return false;
  }
  fail(node, key, "expected true or false, got " + scalar_text(node));
}

std::string Reader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, "expected text, got " + scalar_text(node));
  return node.Scalar();
}

}  // namespace macrocrash::yaml_input
