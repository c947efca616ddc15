// Reading YAML input with locations: typed getters that convert unit strings, reject unknown
// keys with a "did you mean" suggestion, and throw InputError naming file, line and key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/core/units.hpp"

namespace macrocrash::yaml_input {

// Closest candidate within a small edit distance, or empty.
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

// Loads a file; empty files, unreadable files and YAML syntax errors become InputError.
YAML::Node load_file(const std::string& path);

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  // A top-level key that came from another file (a model's `include`): errors under it name
  // that file.
  void set_file_of(const std::string& top_key, std::string file) {
    file_of_[top_key] = std::move(file);
  }
  // The file that holds a key path (`sections.rail.width`, `members[3]`).
  const std::string& file_of(const std::string& key) const;
  // A document read (a file's top-level map): an empty value there is reported at its key.
  void add_document(const YAML::Node& root) { documents_.push_back(root); }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& message) const;

  // The node must be a map whose keys are all in `allowed`.
  void expect_map(const YAML::Node& node, const std::string& key,
                  const std::vector<std::string_view>& allowed) const;
  void reject_duplicate_keys(const YAML::Node& map, const std::string& key) const;
  void reject_merge_key(const YAML::Node& map, const std::string& key) const;
  const YAML::Node require(const YAML::Node& map, const std::string& parent,
                           const std::string& key) const;

  double quantity(const YAML::Node& node, const std::string& key, units::Dimension dim) const;
  double positive(const YAML::Node& node, const std::string& key, units::Dimension dim,
                  double upper_bound) const;
  std::optional<double> optional_positive(const YAML::Node& map, const std::string& parent,
                                          const std::string& key, units::Dimension dim,
                                          double upper_bound) const;
  int integer(const YAML::Node& node, const std::string& key, int lo, int hi) const;
  // A ratio (Poisson's, friction, a strain): a number with no unit, an angle's included
  // (`nu: 0.3 rad` was taken as 0.3).
  double ratio(const YAML::Node& node, const std::string& key) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;
  std::string string(const YAML::Node& node, const std::string& key) const;

 private:
  // Where a null value's key stands in the documents (its own mark is the token after it).
  std::optional<YAML::Mark> key_mark_of(const YAML::Node& value) const;

  std::string file_;
  std::map<std::string, std::string> file_of_;
  std::vector<YAML::Node> documents_;
};

}  // namespace macrocrash::yaml_input
