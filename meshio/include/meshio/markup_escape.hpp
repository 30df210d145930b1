#pragma once
// Text placed in XML or HTML (element text and quoted attribute values): the one escape used by
// every writer of markup (VTU/PVD files, the HTML report), so that a node-set name, a title or
// a caption can never break the file.

#include <string>
#include <string_view>

namespace wvbi {

// & < > " ' as entities; every other byte unchanged (UTF-8 passes through).
std::string escape_markup(std::string_view text);

}  // namespace wvbi
