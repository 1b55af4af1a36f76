#pragma once
// The little XML the project writes itself (the .pvd and .xmf indexes): attribute escaping.
#include <string>
#include <string_view>

namespace fieldkit {

// `text` with & < > " ' replaced by their entities, for an attribute value or element text.
std::string xmlEscape(std::string_view text);

} // namespace fieldkit
