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
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  return n.IsScalar() ? n.Scalar() : std::string(n.IsSequence() ? "a list" : "a map");
}

// Finds `value` under `node`: the mark of the key it stands under (for a list's item, the key
// of the list). A budget of nodes visited bounds the walk through aliases (an alias bomb).
std::optional<YAML::Mark> find_key_mark(const YAML::Node& node, const YAML::Node& value,
                                        const std::optional<YAML::Mark>& enclosing, long& budget) {
  if (--budget < 0) return std::nullopt;
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (kv.first.is(value) || kv.second.is(value)) return kv.first.Mark();
      if (auto m = find_key_mark(kv.second, value, kv.first.Mark(), budget)) return m;
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      if (item.is(value)) return enclosing ? *enclosing : item.Mark();
      if (auto m = find_key_mark(item, value, enclosing, budget)) return m;
    }
  }
  return std::nullopt;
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

std::optional<YAML::Mark> Reader::key_mark_of(const YAML::Node& value) const {
  long budget = 1000000;
  for (const YAML::Node& d : documents_)
    if (auto m = find_key_mark(d, value, std::nullopt, budget)) return m;
  return std::nullopt;
}

void Reader::fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  // A node made by the program (the map an include merges) has no place in a file: the file's
  // start names it then.
  int line = 1, col = 1;
  YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  // An empty value's mark is that of whatever follows it (the next line, past the file's end):
  // its key's is where the user wrote it.
  if (at.IsDefined() && at.IsNull())
    if (const auto k = key_mark_of(at)) mark = *k;
  if (mark.line >= 0) {
    line = mark.line + 1;
    col = mark.column + 1;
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

void Reader::reject_merge_key(const YAML::Node& map, const std::string& key) const {
  // yaml-cpp keeps a merge key as a key of its own: it would merge nothing.
  for (const auto& kv : map)
    if (kv.first.IsScalar() && kv.first.Scalar() == "<<")
      fail(kv.first, key.empty() ? "<<" : key + ".<<",
           "merge keys ('<<') are not supported: write the keys out (anchors and aliases of "
           "whole values work)");
}

void Reader::expect_map(const YAML::Node& node, const std::string& key,
                        const std::vector<std::string_view>& allowed) const {
  if (!node.IsMap()) fail(node, key, "expected a map, got " + scalar_text(node));
  std::vector<std::string> names(allowed.begin(), allowed.end());
  reject_duplicate_keys(node, key);
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    if (std::find(names.begin(), names.end(), k) != names.end()) continue;
    reject_merge_key(node, key);
    const std::string hint = closest(k, names);
    std::string msg = "unknown key";
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    fail(kv.first, key.empty() ? k : key + "." + k, msg);
  }
}

const YAML::Node Reader::require(const YAML::Node& map, const std::string& parent,
                                 const std::string& key) const {
  const YAML::Node n = map[key];
  const std::string path = parent.empty() ? key : parent + "." + key;
  if (!n.IsDefined() && map.IsMap()) reject_merge_key(map, parent);  // the key may be in it
  if (!n.IsDefined()) fail(map, path, "required key is missing");
  // `control:` with nothing after it is there, but empty: said so at the key.
  if (n.IsNull()) fail(n, path, "has no value");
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
  if (!n.IsDefined()) return std::nullopt;
  // An empty value is no default: the user meant to give one.
  if (n.IsNull()) fail(n, parent + "." + key, "has no value (leave the key out for the default)");
  return positive(n, parent + "." + key, dim, upper_bound);
}

int Reader::integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
  const double v = quantity(node, key, units::kDimensionless);
  if (v != std::floor(v)) fail(node, key, "expected a whole number, got '" + node.Scalar() + "'");
  if (v < lo || v > hi)
    fail(node, key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return int(v);
}

double Reader::ratio(const YAML::Node& node, const std::string& key) const {
  const double v = quantity(node, key, units::kDimensionless);
  try {
    if (units::parse_quantity(node.Scalar()).dimension_given)
      fail(node, key, "is a ratio, a number without a unit, got '" + node.Scalar() + "'");
  } catch (const units::UnitError& e) {
    fail(node, key, e.message);
  }
  return v;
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
