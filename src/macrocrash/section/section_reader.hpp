// Reads a section file (`section:` and `material:` maps, issue "Foundation and cross-section
// crush analysis" §2) into a SectionSpec and a Material, validating every value.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "macrocrash/core/yaml_input.hpp"
#include "macrocrash/material/material.hpp"
#include "macrocrash/section/geometry.hpp"

namespace macrocrash::section {

struct SectionInput {
  SectionSpec spec;
  material::Material material;
  std::optional<double> length;  // section.length: member length for the global checks
  int line = 0, column = 0;      // where the section map starts in the file (messages)
};

// Throws InputError.
SectionInput read_section_file(const std::string& path);

// The pieces, for readers of other files (the model file) that embed sections and materials.
SectionSpec read_section_map(const yaml_input::Reader& in, const YAML::Node& node,
                             const std::string& key,
                             std::initializer_list<std::string_view> extra_keys);
// Throws InputError at the polyline or weld when the geometry cannot form a wall graph.
void check_section_geometry(const yaml_input::Reader& in, const YAML::Node& node,
                            const std::string& key, const SectionSpec& spec);
material::Material read_material_map(const yaml_input::Reader& in, const YAML::Node& node,
                                     const std::string& key,
                                     std::initializer_list<std::string_view> extra_keys);

}  // namespace macrocrash::section
