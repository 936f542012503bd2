#pragma once
// Text inside XML and HTML (SVG figures, JUnit files, the report page): the five characters
// that markup gives meaning to as entities, control characters but the line end as spaces
// (XML 1.0 does not allow them).

#include <string>
#include <string_view>

namespace ltsim::sim {

std::string xml_escaped(std::string_view text);

}  // namespace ltsim::sim
