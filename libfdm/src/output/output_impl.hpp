// Private to libfdm: parsing of <output> directives (used by the aircraft and script loaders)
// and the record writers of OutputRun.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fdm/output.hpp"
#include "xml/element.hpp"

namespace fdm::internal {

// Parses one <output> element. A file= attribute loads the directive from that file, looked for
// in `base_dir` (the aircraft's or script's folder) and then in `root_dir` (may be empty).
// Throws fdm::XmlError naming file and line for a bad directive.
OutputDirective parse_output_directive(const xml::Element& element, const std::filesystem::path& base_dir,
                                       const std::filesystem::path& root_dir);

// The <output> directives of a script (script.cpp fills them when it parses the script).
const std::vector<OutputDirective>& script_output_directives(const Script& script);
// The <output> directives of an aircraft (definition.cpp fills them when it loads the aircraft).
const std::vector<OutputDirective>& aircraft_output_directives(const AircraftDefinition& definition);

}  // namespace fdm::internal
